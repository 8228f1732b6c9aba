// binnacle serve: the bridge workbench -- the pages of apps/binnacle/web/ and the JSON API of
// workbench_api.hpp over HTTP (cpp-httplib), on loopback unless told otherwise (docs/workbench.md).
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <semaphore>
#include <string>
#include <thread>

#include <fmt/format.h>
#include <httplib.h>

#include "binnacle/core/text.hpp"
#include "binnacle/record/record.hpp"
#include "binnacle/system/process.hpp"
#include "binnacle/version.hpp"
#include "commands.hpp"
#include "web_assets.hpp"
#include "workbench_api.hpp"

namespace binnacle::cli {

namespace {
struct ServeOptions {
    int port = 8080;
    std::string bind = "127.0.0.1";
    std::string db;
    double timeout_s = 60;
    int jobs = 4;
    bool quiet = false;
    bool open = false;
};

/// 127.0.0.0/8, ::1 and "localhost": reachable from this machine only.
bool is_loopback(const std::string& host) {
    return host == "localhost" || host == "::1" || host == "[::1]" || host.rfind("127.", 0) == 0;
}

/// The host name of a Host header ("127.0.0.1:8080" → "127.0.0.1", "[::1]:80" → "[::1]").
std::string host_name(const std::string& header) {
    if (!header.empty() && header.front() == '[') return header.substr(0, header.find(']') + 1);
    return header.substr(0, header.find(':'));
}

std::string url_host(const std::string& bind) {
    return bind.find(':') != std::string::npos && bind.front() != '[' ? "[" + bind + "]" : bind;
}

void set_reply(httplib::Response& res, const ApiReply& r) {
    res.status = r.status;
    res.set_content(r.body, r.content_type.c_str());
}

/// Security headers on every answer: nothing from elsewhere, no framing, no sniffing, no referrer.
void harden(httplib::Response& res) {
    res.set_header("Content-Security-Policy",
                   "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; "
                   "script-src 'self'; object-src 'self'; frame-ancestors 'self'; base-uri 'none'; form-action 'self'");
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_header("Referrer-Policy", "no-referrer");
}

int run_serve(const ServeOptions& o) {
    const std::string db = record_path(o.db);
    {
        // Open (create, migrate, check) the record now, so that a bad file is refused before listening.
        Record check(db, Record::Mode::read_write);
    }
    // The children run the quick binnacle when it started this one (BINNACLE_PROGRAM, command_table.hpp),
    // else this very executable.
    std::error_code ec;
    const char* program = std::getenv("BINNACLE_PROGRAM");
    const std::string exe = program && *program ? std::string(program)
                                                : std::filesystem::read_symlink("/proc/self/exe", ec).string();
    if (ec) throw std::runtime_error("cannot find the binnacle executable (/proc/self/exe): " + ec.message());

    // SIGINT and SIGTERM are taken by one thread (sigwait) that stops the server; block them in every
    // thread the server starts (they inherit this mask). Children get a clean mask (subprocess.cpp).
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    ::signal(SIGPIPE, SIG_IGN);

    httplib::Server server;
    // httplib's default also sets SO_REUSEPORT, which would let a second `binnacle serve` share the port
    // (and the browser's requests) silently. Only SO_REUSEADDR: a restart binds at once, a clash is refused.
    // TCP_NODELAY (inherited by the accepted sockets): a small JSON answer goes out at once, not after
    // the client's delayed ACK (Nagle), which cost 20-40 ms a request.
    server.set_socket_options([](socket_t sock) {
        int yes = 1;
        ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
        ::setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
    });
    server.set_keep_alive_timeout(2);  // short: a stop never waits long for an idle browser connection
    server.set_keep_alive_max_count(100);
    server.set_read_timeout(10, 0);
    server.set_write_timeout(30, 0);
    server.set_payload_max_length(2u << 20);  // 2 MiB: a swing CSV is a few kB; a larger body gets 413

    const bool loopback = is_loopback(o.bind);
    auto jobs = std::make_shared<std::counting_semaphore<64>>(o.jobs);
    const auto timeout = std::chrono::milliseconds(static_cast<long long>(o.timeout_s * 1000));

    server.set_pre_routing_handler([loopback](const httplib::Request& req, httplib::Response& res) {
        harden(res);
        // On loopback, only this machine's names: a page elsewhere cannot reach the API through DNS rebinding.
        const std::string host = host_name(req.get_header_value("Host"));
        if (loopback && !is_loopback(host)) {
            set_reply(res, error_reply(403, fmt::format("Host '{}' refused: this workbench answers to "
                                                        "127.0.0.1 or localhost only", host)));
            return httplib::Server::HandlerResponse::Handled;
        }
        // A page from another site may not drive the API (it could not send JSON without a preflight anyway).
        if (req.has_header("Origin")) {
            const std::string origin = req.get_header_value("Origin");
            if (origin != "http://" + req.get_header_value("Host")) {
                set_reply(res, error_reply(403, fmt::format("Origin '{}' refused", origin)));
                return httplib::Server::HandlerResponse::Handled;
            }
        }
        return httplib::Server::HandlerResponse::Unhandled;
    });

    // The pages: looked up by exact name in the embedded table, never in the file system.
    server.Get(R"(/([A-Za-z0-9._-]*))", [](const httplib::Request& req, httplib::Response& res) {
        std::string name = req.matches[1];
        if (name.empty()) name = "index.html";
        for (const auto& a : web_assets())
            if (a.name == name) {
                res.set_header("Cache-Control", "no-cache");
                res.set_content(std::string(a.data), std::string(a.content_type).c_str());
                return;
            }
        set_reply(res, error_reply(404, fmt::format("no page '/{}'", name)));
    });

    server.Get("/api/info", [db](const httplib::Request&, httplib::Response& res) {
        nlohmann::json cmds = nlohmann::json::array();
        for (const auto& c : api_commands())
            cmds.push_back({{"path", c.path}, {"get", c.read_only}, {"options", c.options},
                            {"stdin_options", c.stdin_options}});
        const nlohmann::json j = {{"ok", true}, {"name", "binnacle"}, {"version", version_string}, {"db", db},
                                  {"commands", cmds}};
        res.set_header("Cache-Control", "no-store");
        res.set_content(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
    });

    auto api = [exe, db, jobs, timeout](const httplib::Request& req, httplib::Response& res, bool post) {
        res.set_header("Cache-Control", "no-store");
        const std::string path = req.matches[1];
        const ApiCommand* c = find_api_command(path);
        if (!c) return set_reply(res, error_reply(404, fmt::format("no API endpoint '/api/{}'", path)));
        nlohmann::json options;
        if (post) {
            const std::string type = req.get_header_value("Content-Type");
            if (type.rfind("application/json", 0) != 0)
                return set_reply(res, error_reply(415, "send the options as JSON (Content-Type: application/json)"));
            try {
                options = options_from_body(req.body);
            } catch (const ApiError& e) {
                return set_reply(res, error_reply(e.status, e.message));
            }
        } else {
            if (!c->read_only)
                return set_reply(res, error_reply(405, fmt::format("binnacle {} changes or reads input: POST it", path)));
            std::vector<std::pair<std::string, std::string>> params(req.params.begin(), req.params.end());
            options = options_from_query(params);
        }
        ApiInvocation inv;
        try {
            inv = build_invocation(*c, options, db);
        } catch (const ApiError& e) {
            return set_reply(res, error_reply(e.status, e.message));
        }
        std::string format = "pdf";
        if (c->output == ApiOutput::card && options.contains("format") && options["format"].is_string())
            format = options["format"].get<std::string>();
        inv.args.insert(inv.args.begin(), exe);
        if (!jobs->try_acquire_for(std::chrono::seconds(30)))
            return set_reply(res, error_reply(503, "the workbench is busy: try again"));
        ProcessResult r;
        try {
            r = run_process(inv.args, inv.input, ProcessLimits{timeout, 64u << 20, 1u << 20});
        } catch (...) {
            jobs->release();
            throw;
        }
        jobs->release();
        set_reply(res, reply_for(*c, r, format));
        if (c->output == ApiOutput::card && res.status == 200)
            res.set_header("Content-Disposition", fmt::format("inline; filename=\"deviation-card.{}\"", format));
    };
    server.Get(R"(/api/(.+))", [api](const httplib::Request& q, httplib::Response& s) { api(q, s, false); });
    server.Post(R"(/api/(.+))", [api](const httplib::Request& q, httplib::Response& s) { api(q, s, true); });
    auto not_allowed = [](const httplib::Request&, httplib::Response& res) {
        set_reply(res, error_reply(405, "the workbench's API takes GET and POST"));
    };
    server.Put(R"(/.*)", not_allowed);
    server.Delete(R"(/.*)", not_allowed);
    server.Patch(R"(/.*)", not_allowed);
    server.Options(R"(/.*)", not_allowed);

    server.set_error_handler([](const httplib::Request&, httplib::Response& res) {
        // httplib's own refusals (413 payload too large, 400 malformed request, 404): our JSON shape.
        if (res.body.empty()) {
            const int status = res.status;
            const std::string reason = status == 413   ? "the request is too large (at most 2 MiB)"
                                       : status == 404 ? "not found"
                                                       : fmt::format("HTTP {}", status);
            set_reply(res, error_reply(status, reason));
        }
    });
    server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        std::string what = "internal error";
        try {
            if (ep) std::rethrow_exception(ep);
        } catch (const std::exception& e) {
            what = e.what();
        } catch (...) {
        }
        set_reply(res, error_reply(500, what));
    });
    if (!o.quiet)
        server.set_logger([](const httplib::Request& req, const httplib::Response& res) {
            // The method and the path are the client's bytes: escaped, never written raw to a terminal.
            std::fprintf(stderr, "%s %s %s %d\n", req.remote_addr.c_str(), quote_input(req.method).c_str(),
                         quote_input(req.path).c_str(), res.status);
        });

    int port = o.port;
    if (o.port == 0) {
        port = server.bind_to_any_port(o.bind);
        if (port < 0) throw std::runtime_error(fmt::format("cannot listen on {} (any port)", o.bind));
    } else if (!server.bind_to_port(o.bind, o.port)) {
        throw std::runtime_error(fmt::format("cannot listen on {}:{}: is another program (or binnacle serve) "
                                             "using the port? Try --port 0 for any free one",
                                             o.bind, o.port));
    }
    if (!loopback) {
        std::fprintf(stderr,
                     "binnacle serve: WARNING: listening on %s, not on loopback. Anyone who can reach this machine on\n"
                     "binnacle serve: WARNING: port %d can read AND CHANGE the compass record %s.\n"
                     "binnacle serve: WARNING: There is no login and no encryption. Use it only on a closed network\n"
                     "binnacle serve: WARNING: you trust; --bind 127.0.0.1 (the default) keeps it on this machine.\n",
                     o.bind.c_str(), port, db.c_str());
    }
    const std::string url = fmt::format("http://{}:{}/", url_host(o.bind), port);
    std::fprintf(stderr, "binnacle serve: listening on %s (record %s); Ctrl-C stops\n", url.c_str(), db.c_str());
    // --open (the desktop entry): the user's browser at the page, through xdg-open, which is left to run.
    int opener = -1;
    if (o.open) {
        const std::string browser_host = o.bind == "0.0.0.0" || o.bind == "::" ? "127.0.0.1" : url_host(o.bind);
        const std::string page = fmt::format("http://{}:{}/", browser_host, port);
        if (const auto xdg_open = binnacle::system::find_program("xdg-open")) {
            try {
                opener = binnacle::system::start_detached({*xdg_open, page});
                std::fprintf(stderr, "binnacle serve: opening %s in the browser (%s)\n", page.c_str(), xdg_open->c_str());
            } catch (const std::exception& e) {
                std::fprintf(stderr, "binnacle serve: --open: %s; open %s in a browser\n", e.what(), page.c_str());
            }
        } else {
            std::fprintf(stderr,
                         "binnacle serve: --open: no xdg-open on PATH (Debian: apt-get install xdg-utils); open %s "
                         "in a browser\n",
                         page.c_str());
        }
    }
    std::fflush(stderr);

    std::atomic<bool> done{false};
    std::thread watcher([&] {
        const timespec tick{0, 200'000'000};
        while (!done.load()) {
            if (opener > 0 && binnacle::system::reap_if_ended(opener)) opener = -1;
            const int sig = ::sigtimedwait(&stop_signals, nullptr, &tick);
            if (sig == SIGINT || sig == SIGTERM) {
                std::fprintf(stderr, "binnacle serve: %s: stopping\n", sig == SIGINT ? "interrupt" : "terminate");
                server.stop();
                return;
            }
        }
    });
    const bool ok = server.listen_after_bind();
    done = true;
    watcher.join();
    std::fprintf(stderr, "binnacle serve: stopped\n");
    return ok || !server.is_running() ? exit_ok : exit_failure;
}
}  // namespace

Runner add_serve(CLI::App& app) {
    auto o = std::make_shared<ServeOptions>();
    CLI::App* cmd = app.add_subcommand("serve", "the bridge workbench: a local web page over the compass record");
    cmd->add_option("--port", o->port, "TCP port (default 8080; 0: any free port, printed on start)")
        ->check(CLI::Range(0, 65535));
    cmd->add_option("--bind", o->bind,
                    "address to listen on (default 127.0.0.1, this machine only; anything else is open to the network)");
    add_db_option(cmd, o->db);
    cmd->add_option("--timeout", o->timeout_s, "seconds one command may take before it is stopped (default 60)")
        ->check(finite_range(1.0, 3600.0));
    cmd->add_option("--jobs", o->jobs, "commands run at once (default 4)")->check(CLI::Range(1, 64));
    cmd->add_flag("--quiet", o->quiet, "no access log on standard error");
    cmd->add_flag("--open", o->open, "once listening, open the page in the desktop's browser (xdg-open)");
    describe(*cmd,
             "  binnacle serve                       # then open http://127.0.0.1:8080/ in a browser\n"
             "  binnacle serve --port 0 --open       # any free port, the browser opened at it (the desktop entry)\n"
             "  binnacle serve --port 8090 --db ~/ship/mv-example.db\n"
             "  binnacle serve --port 0              # any free port; the address is printed\n"
             "The pages and the JSON API (docs/workbench.md) run the same commands as this CLI. Ctrl-C (SIGINT) or\n"
             "SIGTERM stops the server cleanly.");
    return [o] { return run_serve(*o); };
}

}  // namespace binnacle::cli
