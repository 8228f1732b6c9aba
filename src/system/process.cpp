#include "binnacle/system/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace binnacle::system {

namespace {

struct SpawnActions {
    posix_spawn_file_actions_t a;
    SpawnActions() { posix_spawn_file_actions_init(&a); }
    ~SpawnActions() { posix_spawn_file_actions_destroy(&a); }
    SpawnActions(const SpawnActions&) = delete;
    SpawnActions& operator=(const SpawnActions&) = delete;
};

struct SpawnAttr {
    posix_spawnattr_t a;
    SpawnAttr() { posix_spawnattr_init(&a); }
    ~SpawnAttr() { posix_spawnattr_destroy(&a); }
    SpawnAttr(const SpawnAttr&) = delete;
    SpawnAttr& operator=(const SpawnAttr&) = delete;
};

/// A server blocks SIGINT/SIGTERM in its threads to wait for them, and ignores SIGPIPE; a test runner may
/// ignore SIGPIPE: the child starts with none blocked and with the default dispositions (plus `more_flags`).
void clean_signal_state(SpawnAttr& attr, int more_flags) {
    sigset_t none, defaults;
    sigemptyset(&none);
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    posix_spawnattr_setsigmask(&attr.a, &none);
    posix_spawnattr_setsigdefault(&attr.a, &defaults);
    posix_spawnattr_setflags(&attr.a, static_cast<short>(POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | more_flags));
}

/// Both ends close-on-exec: the child gets its copies by dup2.
void make_pipe(int fd[2]) {
    if (::pipe2(fd, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
}

void close_pair(int fd[2]) {
    for (int i = 0; i < 2; ++i)
        if (fd[i] >= 0) ::close(fd[i]), fd[i] = -1;
}

/// write(2) with SIGPIPE blocked in this thread; a SIGPIPE the write raised is taken back (sigtimedwait),
/// so a child that stops reading its input never kills or interrupts the caller.
ssize_t write_no_sigpipe(int fd, const char* data, std::size_t size) {
    sigset_t pipe_set, old;
    sigemptyset(&pipe_set);
    sigaddset(&pipe_set, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
    sigset_t pending;
    sigpending(&pending);
    const bool was_pending = sigismember(&pending, SIGPIPE) == 1;
    const ssize_t w = ::write(fd, data, size);
    const int err = errno;
    if (w < 0 && err == EPIPE && !was_pending) {
        const timespec zero{0, 0};
        while (::sigtimedwait(&pipe_set, nullptr, &zero) < 0 && errno == EINTR) {
        }
    }
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    errno = err;
    return w;
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ProcessOptions& options)
    : input_(options.input), keep_open_(options.input && options.keep_input_open), timeout_(options.timeout), max_out_(options.max_stdout), max_err_(options.max_stderr) {
    if (argv.empty()) throw std::runtime_error("run_process: no program");
    const bool on_terminal = !options.terminal.empty();
    int in[2] = {-1, -1}, out[2] = {-1, -1}, err[2] = {-1, -1};
    try {
        if (input_) make_pipe(in);
        if (!on_terminal) make_pipe(out), make_pipe(err);
    } catch (...) {
        close_pair(in), close_pair(out), close_pair(err);
        throw;
    }
    SpawnActions act;
    if (input_) posix_spawn_file_actions_adddup2(&act.a, in[0], STDIN_FILENO);
    else posix_spawn_file_actions_addopen(&act.a, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    if (on_terminal) {
        posix_spawn_file_actions_addopen(&act.a, STDOUT_FILENO, options.terminal.c_str(), O_RDWR, 0);
        posix_spawn_file_actions_adddup2(&act.a, STDOUT_FILENO, STDERR_FILENO);
    } else {
        posix_spawn_file_actions_adddup2(&act.a, out[1], STDOUT_FILENO);
        posix_spawn_file_actions_adddup2(&act.a, err[1], STDERR_FILENO);
    }
    if (!options.cwd.empty()) posix_spawn_file_actions_addchdir_np(&act.a, options.cwd.c_str());

    SpawnAttr attr;
    clean_signal_state(attr, on_terminal ? POSIX_SPAWN_SETSID : 0);

    std::vector<char*> args;
    args.reserve(argv.size() + 1);
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    std::vector<char*> env;
    if (options.environment) {
        for (const auto& e : *options.environment) env.push_back(const_cast<char*>(e.c_str()));
        env.push_back(nullptr);
    }
    start_ = std::chrono::steady_clock::now();
    pid_t pid = -1;
    const int rc = ::posix_spawn(&pid, argv[0].c_str(), &act.a, &attr.a, args.data(),
                                 options.environment ? env.data() : environ);
    // The parent keeps its ends only.
    for (int* fd : {&in[0], &out[1], &err[1]})
        if (*fd >= 0) ::close(*fd), *fd = -1;
    if (rc != 0) {
        close_pair(in), close_pair(out), close_pair(err);
        throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
    }
    pid_ = pid;
    in_fd_ = in[1], out_fd_ = out[0], err_fd_ = err[0];
    for (int fd : {in_fd_, out_fd_, err_fd_})
        if (fd >= 0) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    if (input_ && input_->empty() && !keep_open_) close_fd(in_fd_);
}

void ChildProcess::write_input(const std::string& text) {
    if (!keep_open_ || in_fd_ < 0) throw std::logic_error("write_input: the child's standard input is not kept open");
    input_->erase(0, written_);
    written_ = 0;
    input_->append(text);
}

void ChildProcess::close_input() {
    keep_open_ = false;
    if (input_ && written_ >= input_->size()) close_fd(in_fd_);
}

ChildProcess::~ChildProcess() {
    if (pid_ > 0 && !reaped_) {
        ::kill(pid_, SIGKILL);
        reap(true);
    }
    close_fd(in_fd_), close_fd(out_fd_), close_fd(err_fd_);
}

void ChildProcess::close_fd(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
}

void ChildProcess::reap(bool block) {
    if (reaped_ || pid_ <= 0) return;
    int status = 0;
    pid_t r;
    while ((r = ::waitpid(pid_, &status, block ? 0 : WNOHANG)) < 0 && errno == EINTR) {
    }
    if (r != pid_) return;
    reaped_ = true;
    status_ = status;
    result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool ChildProcess::pump(std::chrono::milliseconds wait) {
    if (out_fd_ < 0 && err_fd_ < 0) {
        close_fd(in_fd_);  // nobody is left to read what the child writes: it gets no more input either
        return false;
    }
    pollfd p[3];
    nfds_t n = 0;
    int idx_in = -1, idx_out = -1, idx_err = -1;
    if (in_fd_ >= 0 && written_ < input_->size()) idx_in = static_cast<int>(n), p[n++] = {in_fd_, POLLOUT, 0};
    if (out_fd_ >= 0) idx_out = static_cast<int>(n), p[n++] = {out_fd_, POLLIN, 0};
    if (err_fd_ >= 0) idx_err = static_cast<int>(n), p[n++] = {err_fd_, POLLIN, 0};
    const int ready = ::poll(p, n, static_cast<int>(std::max<long long>(0, wait.count())));
    if (ready <= 0) return true;  // nothing yet, or EINTR: the caller asks again
    if (idx_in >= 0 && (p[idx_in].revents & (POLLOUT | POLLERR | POLLHUP))) {
        const ssize_t w = write_no_sigpipe(in_fd_, input_->data() + written_, input_->size() - written_);
        if (w > 0) written_ += static_cast<std::size_t>(w);
        if (w < 0 && errno != EAGAIN && errno != EINTR) {
            written_ = input_->size();  // the child closed its stdin
            keep_open_ = false;
        }
        if (written_ >= input_->size() && !keep_open_) close_fd(in_fd_);
    }
    char buf[65536];
    auto drain = [&](int idx, int& fd, std::string& sink, std::size_t max) {
        if (idx < 0 || !(p[idx].revents & (POLLIN | POLLERR | POLLHUP))) return;
        const ssize_t got = ::read(fd, buf, sizeof buf);
        if (got > 0) {
            sink.append(buf, static_cast<std::size_t>(got));
            if (sink.size() > max) {
                sink.resize(max);
                result_.truncated = true;
            }
        } else if (got == 0 || (errno != EAGAIN && errno != EINTR)) {
            close_fd(fd);
        }
    };
    drain(idx_out, out_fd_, result_.out, max_out_);
    drain(idx_err, err_fd_, result_.err, max_err_);
    return out_fd_ >= 0 || err_fd_ >= 0;
}

void ChildProcess::signal(int sig) {
    if (pid_ > 0 && !reaped_) ::kill(pid_, sig);
}

bool ChildProcess::running() {
    reap(false);
    return pid_ > 0 && !reaped_;
}

ProcessResult ChildProcess::wait(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        if (result_.truncated) break;
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            result_.timed_out = true;
            break;
        }
        if (!pump(std::min(left, std::chrono::milliseconds(1000)))) break;
    }
    if ((result_.timed_out || result_.truncated) && !reaped_) {
        ::kill(pid_, SIGKILL);
        killed_ = true;
    }
    close_fd(in_fd_), close_fd(out_fd_), close_fd(err_fd_);
    reap(true);
    if (WIFEXITED(status_) && !killed_) {
        result_.exited = true;
        result_.exit_code = WEXITSTATUS(status_);
    } else if (WIFSIGNALED(status_)) {
        result_.term_signal = WTERMSIG(status_);
    }
    return result_;
}

ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
    ChildProcess child(argv, options);
    return child.wait();
}

int start_detached(const std::vector<std::string>& argv) {
    if (argv.empty()) throw std::runtime_error("start_detached: no program");
    SpawnActions act;
    posix_spawn_file_actions_addopen(&act.a, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&act.a, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&act.a, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    SpawnAttr attr;
    clean_signal_state(attr, POSIX_SPAWN_SETSID);
    std::vector<char*> args;
    args.reserve(argv.size() + 1);
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = -1;
    const int rc = ::posix_spawn(&pid, argv[0].c_str(), &act.a, &attr.a, args.data(), environ);
    if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
    return static_cast<int>(pid);
}

bool reap_if_ended(int pid) {
    int status = 0;
    const pid_t r = ::waitpid(static_cast<pid_t>(pid), &status, WNOHANG);
    return r == pid || (r < 0 && errno == ECHILD);
}

std::optional<std::string> find_program(const std::string& name) {
    if (name.empty() || name.find('/') != std::string::npos) return std::nullopt;
    const char* path = std::getenv("PATH");
    const std::string dirs = path != nullptr && *path != '\0' ? path : "/usr/bin:/bin";
    std::size_t from = 0;
    while (from <= dirs.size()) {
        const std::size_t colon = std::min(dirs.find(':', from), dirs.size());
        const std::string dir = dirs.substr(from, colon - from);
        const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
        std::error_code ec;
        if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
            return candidate.string();
        from = colon + 1;
    }
    return std::nullopt;
}

}  // namespace binnacle::system
