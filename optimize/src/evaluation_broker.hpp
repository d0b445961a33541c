// EvaluationBroker: NLopt asks for one point at a time, the simulator is fastest on
// batches. Each search runs in its own thread and, for a point it has not seen, hands
// the candidate to the broker and waits; the broker (the run's main thread) waits until
// every search still running is waiting, then evaluates them all as one batch. Batches
// are made of whoever is waiting, which depends on timing, but no result depends on its
// batch (DesignProblem::evaluate), so the run is the same at any thread count.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

#include "hydroride/optimize/design_problem.hpp"

namespace hydroride::optimize::detail {

class EvaluationBroker {
 public:
  EvaluationBroker(const DesignProblem& problem, int threads, int clients)
      : problem_(&problem), threads_(threads), clients_(clients) {}

  // From a search thread: blocks until the candidate is evaluated; rethrows what the
  // evaluation threw.
  PointResult evaluate(const Candidate& candidate) {
    Request request{&candidate, {}, nullptr, false};
    std::unique_lock lock(mutex_);
    pending_.push_back(&request);
    if (static_cast<int>(pending_.size()) == clients_) wake_broker_.notify_one();
    wake_clients_.wait(lock, [&] { return request.done; });
    if (request.error) std::rethrow_exception(request.error);
    return std::move(request.result);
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
      std::vector<Request*> batch;
      batch.swap(pending_);
      lock.unlock();
      std::vector<Candidate> candidates;
      candidates.reserve(batch.size());
      for (const Request* r : batch) candidates.push_back(*r->candidate);
      try {
        auto results = problem_->evaluate(candidates, threads_);
        for (std::size_t k = 0; k < batch.size(); ++k) batch[k]->result = std::move(results[k]);
      } catch (...) {
        for (Request* r : batch) r->error = std::current_exception();
      }
      if (after_batch) after_batch(static_cast<int>(batch.size()));
      lock.lock();
      for (Request* r : batch) r->done = true;
      wake_clients_.notify_all();
    }
  }

 private:
  struct Request {
    const Candidate* candidate;
    PointResult result;
    std::exception_ptr error;
    bool done;
  };
  const DesignProblem* problem_;
  int threads_;
  int clients_;
  std::vector<Request*> pending_;
  std::mutex mutex_;
  std::condition_variable wake_broker_, wake_clients_;
};

}  // namespace hydroride::optimize::detail
