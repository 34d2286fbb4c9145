// A job evolved to its end (or a stop), stored, followed and printed: `run` and `resume`.
#pragma once

#include <mpi.h>

#include <optional>
#include <ostream>
#include <vector>

#include "evo/run.hpp"
#include "io/job/job_params.hpp"
#include "jobs/cli/console_options.hpp"
#include "jobs/store/experiment_store.hpp"

namespace benthic {

// How a session began: a new experiment (`benthic run`) or a continued one (`benthic resume`).
enum class SessionStart { started, resumed };

// Evolves `runs` to the end of the job, or until a stop signal (SIGTERM, SIGUSR1, SIGINT),
// storing everything in `store`, following it in events.jsonl and status.json
// (jobs/monitor/experiment_monitor.hpp) and printing progress on `out` as `console` asks; the
// evaluations go to the MPI farm on `farm` (this process its rank 0) when it has workers, else
// run in this process. Returns true when every run finished.
bool evolve_and_store(std::vector<Run> runs, const JobParams& job, ExperimentStore& store,
                      std::optional<MPI_Comm> farm, SessionStart start,
                      const ConsoleOptions& console, std::ostream& out);

}  // namespace benthic
