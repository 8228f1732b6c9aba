#include "subprocess.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace binnacle::cli {

namespace {
/// A pipe whose ends close themselves; both ends close-on-exec (the child gets copies by dup2).
struct Pipe {
    int fd[2] = {-1, -1};
    Pipe() {
        if (::pipe2(fd, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    }
    ~Pipe() { close_both(); }
    Pipe(const Pipe&) = delete;
    Pipe& operator=(const Pipe&) = delete;
    void close_end(int i) {
        if (fd[i] >= 0) ::close(fd[i]);
        fd[i] = -1;
    }
    void close_both() { close_end(0), close_end(1); }
};

struct SpawnActions {
    posix_spawn_file_actions_t a;
    SpawnActions() { posix_spawn_file_actions_init(&a); }
    ~SpawnActions() { posix_spawn_file_actions_destroy(&a); }
    SpawnActions(const SpawnActions&) = delete;
    SpawnActions& operator=(const SpawnActions&) = delete;
};
}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, const std::string& input, const ProcessLimits& limits) {
    if (argv.empty()) throw std::runtime_error("run_process: no program");
    Pipe in, out, err;
    SpawnActions act;
    posix_spawn_file_actions_adddup2(&act.a, in.fd[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&act.a, out.fd[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&act.a, err.fd[1], STDERR_FILENO);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    // The server blocks SIGINT/SIGTERM in its threads to wait for them; the child starts with none blocked
    // and with the default dispositions.
    sigset_t none, defaults;
    sigemptyset(&none);
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

    std::vector<char*> args;
    args.reserve(argv.size() + 1);
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = -1;
    const int rc = ::posix_spawn(&pid, argv[0].c_str(), &act.a, &attr, args.data(), environ);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
    in.close_end(0), out.close_end(1), err.close_end(1);
    ::fcntl(in.fd[1], F_SETFL, O_NONBLOCK);

    ProcessResult r;
    std::size_t written = 0;
    if (input.empty()) in.close_end(1);
    const auto deadline = std::chrono::steady_clock::now() + limits.timeout;
    bool killed = false;
    char buf[65536];
    while (out.fd[0] >= 0 || err.fd[0] >= 0) {
        pollfd p[3];
        nfds_t n = 0;
        int idx_in = -1, idx_out = -1, idx_err = -1;
        if (in.fd[1] >= 0) idx_in = static_cast<int>(n), p[n++] = {in.fd[1], POLLOUT, 0};
        if (out.fd[0] >= 0) idx_out = static_cast<int>(n), p[n++] = {out.fd[0], POLLIN, 0};
        if (err.fd[0] >= 0) idx_err = static_cast<int>(n), p[n++] = {err.fd[0], POLLIN, 0};
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            r.timed_out = true;
            break;
        }
        const int ready = ::poll(p, n, static_cast<int>(std::min<long long>(left.count(), 1000)));
        if (ready < 0) {
            if (errno == EINTR) continue;
            break;
        }
        if (idx_in >= 0 && (p[idx_in].revents & (POLLOUT | POLLERR | POLLHUP))) {
            const ssize_t w = ::write(in.fd[1], input.data() + written, input.size() - written);
            if (w > 0) written += static_cast<std::size_t>(w);
            if (w < 0 && errno != EAGAIN && errno != EINTR) written = input.size();  // the child closed its stdin
            if (written >= input.size()) in.close_end(1);
        }
        auto drain = [&](int idx, Pipe& pipe, std::string& sink, std::size_t max) {
            if (idx < 0 || !(p[idx].revents & (POLLIN | POLLERR | POLLHUP))) return;
            const ssize_t got = ::read(pipe.fd[0], buf, sizeof buf);
            if (got > 0) {
                sink.append(buf, static_cast<std::size_t>(got));
                if (sink.size() > max) {
                    sink.resize(max);
                    r.truncated = true;
                }
            } else if (got == 0 || (errno != EAGAIN && errno != EINTR)) {
                pipe.close_end(0);
            }
        };
        drain(idx_out, out, r.out, limits.max_stdout);
        drain(idx_err, err, r.err, limits.max_stderr);
        if (r.truncated) break;
    }
    if (r.timed_out || r.truncated) {
        ::kill(pid, SIGKILL);
        killed = true;
    }
    in.close_both(), out.close_both(), err.close_both();
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status) && !killed) {
        r.exited = true;
        r.exit_code = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
        r.term_signal = WTERMSIG(status);
    }
    return r;
}

}  // namespace binnacle::cli
