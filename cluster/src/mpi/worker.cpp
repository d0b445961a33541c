#include "worker.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include <mpi.h>

#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/cluster/codec.hpp"
#include "hydroride/input_error.hpp"
#include "messages.hpp"

namespace hydroride::cluster::mpi {

namespace {

// Fault injection for the tests of a failing rank: HYDRORIDE_TEST_FAIL_RANK=<rank>:<n>
// makes that rank throw on its n-th cell (counted from 1). Unset, it does nothing.
bool injected_failure(int rank, long cell) {
  const char* spec = std::getenv("HYDRORIDE_TEST_FAIL_RANK");
  if (!spec) return false;
  int fail_rank = -1;
  long fail_cell = -1;
  return std::sscanf(spec, "%d:%ld", &fail_rank, &fail_cell) == 2 && fail_rank == rank && fail_cell == cell;
}

// Runs one cell message; the answer is the result message.
std::vector<char> answer_cell(int rank, long cell_number, ByteReader& in,
                           const std::map<std::uint64_t, Scenario>& scenarios) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const std::uint64_t cell = in.u64();
  ByteWriter out;
  out.u64(cell);
  try {
    const std::uint64_t scenario_id = in.u64();
    const int threads = in.i32();
    const int kind = in.i32();
    if (kind != kSimulatedCell && kind != kSpectralCell)
      throw std::runtime_error("cluster: a cell of unknown kind " + std::to_string(kind));
    std::optional<RoadSpectrum> spectrum;
    if (kind == kSpectralCell) spectrum = decode_road_spectrum(in);
    std::vector<Candidate> candidates(static_cast<std::size_t>(in.u64()));
    for (auto& candidate : candidates) candidate = decode_candidate(in);
    const auto scenario = scenarios.find(scenario_id);
    if (scenario == scenarios.end())
      throw std::runtime_error("cluster: a cell of scenario " + std::to_string(scenario_id) + ", never sent");
    if (injected_failure(rank, cell_number))
      throw std::runtime_error("injected failure (HYDRORIDE_TEST_FAIL_RANK) at cell " + std::to_string(cell_number));
    const auto results = run_cell(scenario->second, spectrum ? &*spectrum : nullptr, candidates, threads);
    out.i32(kRan);
    out.f64(std::chrono::duration<double>(Clock::now() - start).count());
    for (const auto& result : results) encode(out, result);
  } catch (const InputError& error) {
    out.i32(kInputError);
    out.f64(std::chrono::duration<double>(Clock::now() - start).count());
    out.str(error.what());
  } catch (const std::exception& error) {
    out.i32(kInternalError);
    out.f64(std::chrono::duration<double>(Clock::now() - start).count());
    out.str(error.what());
  }
  return out.take();
}

}  // namespace

int serve_cells(int rank) {
  std::map<std::uint64_t, Scenario> scenarios;
  long cells = 0;
  for (;;) {
    const Message message = receive(0, MPI_ANY_TAG);
    ByteReader in(message.bytes);
    switch (message.tag) {
      case kStopTag:
        return in.i32();
      case kScenarioTag: {
        const std::uint64_t id = in.u64();
        scenarios[id] = decode_scenario(in);
        break;
      }
      case kCellTag:
        send(answer_cell(rank, ++cells, in, scenarios), 0, kResultTag);
        break;
      default:
        throw std::runtime_error("cluster: a message with unknown tag " + std::to_string(message.tag));
    }
  }
}

}  // namespace hydroride::cluster::mpi
