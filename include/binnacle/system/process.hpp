// binnacle/system/process.hpp -- running a program as a child process: arguments (no shell, no PATH
// search), standard input, working directory, environment, a deadline and output caps; its standard
// output and error captured, its exit status or the signal that ended it.
//
// The one implementation for the workbench server (each request runs the binnacle executable) and for the
// tests (the CLI fixture, the record's kill tests, the server under test). The child starts with posix_spawn
// (thread-safe), no descriptor of the parent's but its three standard ones (every pipe is close-on-exec in
// the parent), an empty signal mask and the default dispositions of SIGPIPE, SIGINT and SIGTERM, whatever
// the parent blocks or ignores. Writing the child's standard input never raises SIGPIPE in the caller.
#pragma once

#include <chrono>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace binnacle::system {

struct ProcessOptions {
    /// Written to the child's standard input, which is then closed (unless keep_input_open); nullopt:
    /// standard input is /dev/null.
    std::optional<std::string> input;
    /// With `input`: standard input stays open after it has been written; ChildProcess::write_input()
    /// adds more, close_input() ends it (a writer that feeds the child line by line, with pauses).
    bool keep_input_open = false;
    /// The child's working directory; empty: the caller's.
    std::string cwd;
    /// The child's whole environment, "NAME=value" each; nullopt: the caller's.
    std::optional<std::vector<std::string>> environment;
    /// run_process() and wait(): the child is killed (SIGKILL) after this, `timed_out` set.
    std::chrono::milliseconds timeout{60'000};
    /// Bytes of standard output / error kept; one more and the child is killed, `truncated` set.
    std::size_t max_stdout = std::numeric_limits<std::size_t>::max();
    std::size_t max_stderr = std::numeric_limits<std::size_t>::max();
    /// A terminal device (a pseudo-terminal's slave): the child runs in a new session with its standard
    /// output and error on that terminal (then nothing is captured); empty: both captured through pipes.
    std::string terminal;
};

struct ProcessResult {
    bool exited = false;     ///< ended by exit() (and not killed here): `exit_code` is meaningful
    int exit_code = -1;
    int term_signal = 0;     ///< the signal that ended it, when not exited
    bool timed_out = false;  ///< killed at the deadline
    bool truncated = false;  ///< killed for writing more than a cap (the stream is cut at the cap)
    std::string out, err;
    double seconds = 0;      ///< from the start to the reaping, wall clock
};

/// A started child. Not thread-safe: one thread at a time (or behind the caller's mutex).
class ChildProcess {
public:
    /// Starts `argv[0]` (a path) with `argv`. Throws std::runtime_error "cannot start PROGRAM: REASON" when
    /// it cannot be started (missing, not executable, the working directory missing…).
    explicit ChildProcess(const std::vector<std::string>& argv, const ProcessOptions& options = {});
    /// A child still running is killed (SIGKILL) and reaped.
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    int pid() const { return pid_; }
    /// Feeds standard input and reads what output is there, waiting at most `wait` for something to happen.
    /// Returns false once both output streams have ended (or none is captured).
    bool pump(std::chrono::milliseconds wait);
    /// With keep_input_open: appends to what is written to the child's standard input (by pump()).
    void write_input(const std::string& text);
    /// With keep_input_open: closes the child's standard input once everything given is written.
    void close_input();
    /// The output read so far.
    const std::string& out() const { return result_.out; }
    const std::string& err() const { return result_.err; }
    /// Sends `sig` to a child not yet reaped.
    void signal(int sig);
    /// Whether the child has not ended yet (reaps it when it has).
    bool running();
    /// Reads both streams to their end, then reaps the child; kills it (SIGKILL) `timeout` from now, or
    /// once a stream passes its cap.
    ProcessResult wait(std::chrono::milliseconds timeout);
    /// wait() with the options' timeout.
    ProcessResult wait() { return wait(timeout_); }

private:
    void close_fd(int& fd);
    void reap(bool block);

    int pid_ = -1;
    int in_fd_ = -1, out_fd_ = -1, err_fd_ = -1;
    std::optional<std::string> input_;
    std::size_t written_ = 0;
    bool keep_open_ = false;  ///< standard input stays open when all of input_ is written
    std::chrono::milliseconds timeout_;
    std::size_t max_out_, max_err_;
    std::chrono::steady_clock::time_point start_;
    bool killed_ = false, reaped_ = false;
    int status_ = 0;
    ProcessResult result_;
};

/// Runs the program to its end (ChildProcess, then wait()).
ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options = {});

/// Starts `argv[0]` (a path) with `argv` and does not wait for it: a program meant to outlive the moment
/// (the browser `binnacle serve --open` asks xdg-open for). It runs in a session of its own, standard
/// input, output and error on /dev/null, with the same clean signal state as ChildProcess. Returns its
/// process id, which the caller reaps with reap_if_ended(). Throws std::runtime_error "cannot start
/// PROGRAM: REASON".
int start_detached(const std::vector<std::string>& argv);

/// Whether the child `pid` (from start_detached) has ended; reaps it when it has. Never blocks.
bool reap_if_ended(int pid);

/// The program `name` found on $PATH as a shell would (the first executable regular file), or nullopt.
/// The runner itself never searches $PATH: a caller that wants a user's program (xdg-open) asks here.
std::optional<std::string> find_program(const std::string& name);

}  // namespace binnacle::system
