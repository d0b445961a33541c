// BatchBroker: NLopt asks for one point at a time, the simulator is fastest on batches.
// Each search runs in its own thread and hands its point to the broker and waits; the
// broker (the run's main thread) waits until every search still running is waiting,
// then evaluates them all as one batch.
//
// A batch is therefore one point of every search still running, a set fixed by the
// searches alone (each is deterministic), and it is handed to `evaluate` ordered by the
// searches' ids, not by who arrived first. So whatever `evaluate` does in order (append
// rows to a log) happens in the same order on every run, at any thread count.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

namespace hydroride::optimize::detail {

template <typename Request, typename Result>
class BatchBroker {
 public:
  // Evaluates a batch (ordered by search id) into one result per request.
  using Evaluate = std::function<std::vector<Result>(std::vector<Request>& batch)>;

  BatchBroker(Evaluate evaluate, int clients) : evaluate_(std::move(evaluate)), clients_(clients) {}

  // From search `search`'s thread: blocks until the request is evaluated; rethrows what
  // the evaluation threw. A search has at most one request in flight.
  Result submit(Request request, int search) {
    Pending pending{std::move(request), {}, nullptr, search, false};
    std::unique_lock lock(mutex_);
    pending_.push_back(&pending);
    if (static_cast<int>(pending_.size()) == clients_) wake_broker_.notify_one();
    wake_clients_.wait(lock, [&] { return pending.done; });
    if (pending.error) std::rethrow_exception(pending.error);
    return std::move(pending.result);
  }

  // From a search thread: it will ask for nothing more.
  void leave() {
    std::lock_guard lock(mutex_);
    --clients_;
    wake_broker_.notify_one();
  }

  // From the main thread: evaluates batches until every search has left; `after_batch`
  // runs after each batch with its size.
  void serve(const std::function<void(int)>& after_batch) {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_broker_.wait(lock, [&] { return clients_ == 0 || static_cast<int>(pending_.size()) == clients_; });
      if (clients_ == 0 && pending_.empty()) return;
      std::vector<Pending*> batch;
      batch.swap(pending_);
      lock.unlock();
      std::sort(batch.begin(), batch.end(), [](const Pending* a, const Pending* b) { return a->search < b->search; });
      std::vector<Request> requests;
      requests.reserve(batch.size());
      for (Pending* p : batch) requests.push_back(std::move(p->request));
      try {
        auto results = evaluate_(requests);
        for (std::size_t k = 0; k < batch.size(); ++k) batch[k]->result = std::move(results[k]);
      } catch (...) {
        for (Pending* p : batch) p->error = std::current_exception();
      }
      if (after_batch) after_batch(static_cast<int>(batch.size()));
      lock.lock();
      for (Pending* p : batch) p->done = true;
      wake_clients_.notify_all();
    }
  }

 private:
  struct Pending {
    Request request;
    Result result;
    std::exception_ptr error;
    int search;
    bool done;
  };
  Evaluate evaluate_;
  int clients_;
  std::vector<Pending*> pending_;
  std::mutex mutex_;
  std::condition_variable wake_broker_, wake_clients_;
};

}  // namespace hydroride::optimize::detail
