// Runs a program (the binnacle executable itself, for the workbench) with arguments and standard input,
// capturing its standard output and error, with limits: no shell, no inherited descriptors, a deadline.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace binnacle::cli {

struct ProcessLimits {
    std::chrono::milliseconds timeout{60'000};  ///< the child is killed (SIGKILL) after this
    std::size_t max_stdout = 64u << 20;          ///< bytes kept; beyond: killed, `truncated` set
    std::size_t max_stderr = 1u << 20;
};

struct ProcessResult {
    bool exited = false;     ///< ended by exit(): `exit_code` is meaningful
    int exit_code = -1;
    int term_signal = 0;     ///< the signal that ended it, when not exited
    bool timed_out = false;  ///< killed at the deadline
    bool truncated = false;  ///< killed for writing more than the limit
    std::string out, err;
};

/// Runs `argv[0]` (a path, not searched in PATH) with `argv`, feeding `input` on its standard input
/// (closed after it), in the caller's working directory and environment. Thread-safe (posix_spawn; the
/// pipes are close-on-exec in the parent). Throws std::runtime_error when the program cannot be started.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& input, const ProcessLimits& limits);

}  // namespace binnacle::cli
