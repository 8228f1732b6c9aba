// binnacle/system/process.hpp: the runner against /bin/sh and coreutils, whose behaviour is known
// independently: exit statuses, signals, the deadline, both streams big at once, input bigger than a pipe,
// a program that does not read its input, input kept open and fed piece by piece, caps, the environment, the working directory, a missing program.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/system/process.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using binnacle::system::ChildProcess;
using binnacle::system::ProcessOptions;
using binnacle::system::ProcessResult;
using binnacle::system::run_process;

ProcessResult sh(const std::string& script, ProcessOptions o = {}) { return run_process({"/bin/sh", "-c", script}, o); }

TEST(Process, ExitCodesAndBothStreams) {
    const ProcessResult r = sh("printf out; printf err >&2; exit 3");
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_EQ(r.term_signal, 0);
    EXPECT_FALSE(r.timed_out);
    EXPECT_FALSE(r.truncated);
    EXPECT_EQ(r.out, "out");
    EXPECT_EQ(r.err, "err");
    EXPECT_EQ(sh("exit 0").exit_code, 0);
    EXPECT_EQ(sh("exit 255").exit_code, 255);
}

TEST(Process, EndedByASignal) {
    const ProcessResult r = sh("kill -TERM $$; sleep 5");
    EXPECT_FALSE(r.exited);
    EXPECT_EQ(r.term_signal, SIGTERM);
    EXPECT_FALSE(r.timed_out);
}

TEST(Process, KilledAtTheDeadline) {
    ProcessOptions o;
    o.timeout = 300ms;
    const auto t0 = std::chrono::steady_clock::now();
    const ProcessResult r = sh("printf started; exec sleep 30", o);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(r.timed_out);
    EXPECT_FALSE(r.exited);
    EXPECT_EQ(r.term_signal, SIGKILL);
    EXPECT_EQ(r.out, "started");
    EXPECT_GE(s, 0.25);
    EXPECT_LT(s, 10.0);
}

TEST(Process, BigOutputOnBothStreamsWithoutDeadlock) {
    // 3 MB on standard error first, then 3 MB on standard output: far more than a pipe holds (64 KiB), so a
    // runner that read one stream to its end before the other would wait forever.
    ProcessOptions o;
    o.timeout = 30s;
    const ProcessResult r = sh("head -c 3000000 /dev/zero >&2; head -c 3000001 /dev/zero; head -c 7 /dev/zero >&2", o);
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_FALSE(r.timed_out);
    EXPECT_EQ(r.out.size(), 3000001u);
    EXPECT_EQ(r.err.size(), 3000007u);
}

TEST(Process, InputBiggerThanAPipeComesBackWhole) {
    std::string input;
    for (int i = 0; input.size() < (5u << 20); ++i) input += std::to_string(i) + "\n";
    ProcessOptions o;
    o.input = input;
    o.timeout = 30s;
    const ProcessResult r = run_process({"/bin/cat"}, o);
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.out.size(), input.size());
    EXPECT_TRUE(r.out == input);
}

TEST(Process, AChildThatDoesNotReadItsInputDoesNotHurtTheCaller) {
    // SIGPIPE at its default (the test runner's own would end it) while the child exits unread.
    struct sigaction old {};
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigaction(SIGPIPE, &dfl, &old);
    ProcessOptions o;
    o.input = std::string(8u << 20, 'x');
    const ProcessResult r = sh("exit 4", o);
    sigaction(SIGPIPE, &old, nullptr);
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.exit_code, 4);
}

TEST(Process, EmptyAndAbsentInputAreEndOfFile) {
    ProcessOptions o;
    EXPECT_EQ(run_process({"/bin/cat"}, o).out, "");
    o.input = "";
    const ProcessResult r = run_process({"/bin/cat"}, o);
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.out, "");
}

TEST(Process, CapsKillAndCut) {
    ProcessOptions o;
    o.max_stdout = 1000;
    o.timeout = 30s;
    const ProcessResult r = run_process({"/usr/bin/yes"}, o);
    EXPECT_TRUE(r.truncated);
    EXPECT_FALSE(r.exited);
    EXPECT_FALSE(r.timed_out);
    EXPECT_EQ(r.out.size(), 1000u);
    EXPECT_EQ(r.out.substr(0, 4), "y\ny\n");
}

TEST(Process, EnvironmentAndWorkingDirectory) {
    ProcessOptions o;
    o.environment = std::vector<std::string>{"BINNACLE_TEST_VAR=port side"};
    o.cwd = fs::temp_directory_path().string();
    const ProcessResult r = sh("printf '%s|%s|%s' \"$BINNACLE_TEST_VAR\" \"${HOME-unset}\" \"$(pwd -P)\"", o);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "port side|unset|" + fs::canonical(fs::temp_directory_path()).string());
}

TEST(Process, ChildStartsWithDefaultSignalsWhateverTheCallerIgnoresOrBlocks) {
    struct sigaction old {};
    struct sigaction ign {};
    ign.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ign, &old);
    sigset_t block, old_mask;
    sigemptyset(&block);
    sigaddset(&block, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &block, &old_mask);
    const ProcessResult r = run_process({"/bin/cat", "/proc/self/status"});
    pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
    sigaction(SIGPIPE, &old, nullptr);
    auto mask = [&](const std::string& key) {
        const auto at = r.out.find("\n" + key + ":");
        if (at == std::string::npos) return ~0ull;
        return std::strtoull(r.out.c_str() + at + key.size() + 2, nullptr, 16);
    };
    EXPECT_EQ(mask("SigIgn") & (1ull << (SIGPIPE - 1)), 0u) << r.out;
    EXPECT_EQ(mask("SigBlk"), 0u) << r.out;
}

TEST(Process, MissingProgramOrDirectoryIsAnError) {
    try {
        run_process({"/no/such/program"});
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "cannot start /no/such/program: No such file or directory");
    }
    ProcessOptions o;
    o.cwd = "/no/such/directory";
    EXPECT_THROW(run_process({"/bin/true"}, o), std::runtime_error);
    EXPECT_THROW(run_process({}), std::runtime_error);
}

TEST(Process, AStartedChildCanBeWatchedSignalledAndReaped) {
    ChildProcess c({"/bin/sh", "-c", "printf ready >&2; exec sleep 30"});
    EXPECT_GT(c.pid(), 0);
    const auto until = std::chrono::steady_clock::now() + 10s;
    while (c.err() != "ready" && std::chrono::steady_clock::now() < until) c.pump(50ms);
    EXPECT_EQ(c.err(), "ready");
    EXPECT_TRUE(c.running());
    c.signal(SIGINT);
    const ProcessResult r = c.wait(10s);
    EXPECT_FALSE(r.timed_out);
    EXPECT_FALSE(r.exited);
    EXPECT_EQ(r.term_signal, SIGINT);
    EXPECT_FALSE(c.running());
    EXPECT_GT(r.seconds, 0.0);
}

TEST(Process, KeptOpenInputIsFedPieceByPieceThenClosed) {
    // cat echoes each piece as it comes; it ends only when its input is closed.
    ProcessOptions o;
    o.input = "first\n";
    o.keep_input_open = true;
    ChildProcess c({"/bin/cat"}, o);
    auto pump_until = [&](const std::string& want) {
        const auto until = std::chrono::steady_clock::now() + 10s;
        while (c.out() != want && std::chrono::steady_clock::now() < until) c.pump(20ms);
        return c.out();
    };
    EXPECT_EQ(pump_until("first\n"), "first\n");
    c.pump(200ms);
    EXPECT_TRUE(c.running()) << "all of the input written, yet standard input stays open";
    c.write_input("second\n");
    EXPECT_EQ(pump_until("first\nsecond\n"), "first\nsecond\n");
    c.write_input("third");
    c.close_input();
    const ProcessResult r = c.wait(10s);
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.out, "first\nsecond\nthird");
    ProcessOptions once;
    once.input = "x";
    ChildProcess closed({"/bin/cat"}, once);
    EXPECT_THROW(closed.write_input("y"), std::logic_error) << "only with keep_input_open";
}

TEST(Process, DestroyingARunningChildKillsAndReapsIt) {
    int pid = 0;
    {
        ChildProcess c({"/bin/sleep", "30"});
        pid = c.pid();
        EXPECT_EQ(::kill(pid, 0), 0);
    }
    EXPECT_NE(::kill(pid, 0), 0) << "the child is gone, reaped (no zombie)";
}

TEST(Process, ADetachedChildRunsInItsOwnSessionAndIsReapedWithoutBlocking) {
    const fs::path dir = fs::temp_directory_path() / ("binnacle-detached-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path mark = dir / "session";
    // The child writes its session id and its parent's session id, then waits to be let go.
    const fs::path go = dir / "go";
    const int pid = binnacle::system::start_detached(
        {"/bin/sh", "-c",
         "ps -o sid= -p $$ > '" + mark.string() + ".tmp' && mv '" + mark.string() + ".tmp' '" + mark.string() +
             "'; while [ ! -e '" + go.string() + "' ]; do sleep 0.02; done"});
    ASSERT_GT(pid, 0);
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (!fs::exists(mark) && std::chrono::steady_clock::now() < deadline) ::usleep(10'000);
    ASSERT_TRUE(fs::exists(mark)) << "the detached child never ran";
    std::ifstream in(mark);
    long sid = 0;
    in >> sid;
    EXPECT_EQ(sid, pid) << "a session of its own: its session id is its process id";
    EXPECT_NE(sid, static_cast<long>(::getsid(0)));
    EXPECT_FALSE(binnacle::system::reap_if_ended(pid)) << "still running: not reaped, and the call did not block";
    std::ofstream(go.string()).put('x');
    bool ended = false;
    while (!(ended = binnacle::system::reap_if_ended(pid)) && std::chrono::steady_clock::now() < deadline) ::usleep(10'000);
    EXPECT_TRUE(ended);
    EXPECT_NE(::kill(pid, 0), 0) << "reaped: no zombie left";
    EXPECT_THROW(binnacle::system::start_detached({"/no/such/program"}), std::runtime_error);
    fs::remove_all(dir);
}

TEST(Process, FindProgramSearchesPathLikeAShell) {
    const auto sh_path = binnacle::system::find_program("sh");
    ASSERT_TRUE(sh_path.has_value());
    EXPECT_TRUE(fs::equivalent(*sh_path, "/bin/sh") || fs::equivalent(*sh_path, "/usr/bin/sh")) << *sh_path;
    EXPECT_FALSE(binnacle::system::find_program("binnacle-no-such-program-here").has_value());
    EXPECT_FALSE(binnacle::system::find_program("").has_value());
    EXPECT_FALSE(binnacle::system::find_program("bin/sh").has_value()) << "a name with a slash is not searched";
    // A directory on $PATH holding a non-executable file of that name is passed over.
    const fs::path dir = fs::temp_directory_path() / ("binnacle-path-" + std::to_string(::getpid()));
    fs::create_directories(dir / "a");
    fs::create_directories(dir / "b");
    std::ofstream(dir / "a" / "tool") << "#!/bin/sh\n";
    std::ofstream(dir / "b" / "tool") << "#!/bin/sh\n";
    fs::permissions(dir / "b" / "tool", fs::perms::owner_all);
    const char* old = std::getenv("PATH");
    const std::string saved = old != nullptr ? old : "";
    ::setenv("PATH", (dir / "a").string().append(":").append((dir / "b").string()).c_str(), 1);
    const auto found = binnacle::system::find_program("tool");
    ::setenv("PATH", saved.c_str(), 1);
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(*found, (dir / "b" / "tool").string());
    fs::remove_all(dir);
}

}  // namespace
