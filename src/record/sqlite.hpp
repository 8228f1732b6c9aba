// Internal: a thin RAII layer over SQLite's C API (bound parameters only).
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace binnacle::detail {

/// An SQLite failure: the message names the statement's purpose and SQLite's own words.
class SqliteError : public std::runtime_error {
public:
    SqliteError(int code, const std::string& what) : std::runtime_error(what), code_(code) {}
    int code() const noexcept { return code_; }

private:
    int code_;
};

class Stmt {
public:
    Stmt(sqlite3* db, std::string_view sql);
    ~Stmt();
    Stmt(const Stmt&) = delete;
    Stmt& operator=(const Stmt&) = delete;

    Stmt& bind(int i, std::int64_t v);
    Stmt& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
    Stmt& bind(int i, double v);
    Stmt& bind(int i, const std::string& v);
    Stmt& bind(int i, const char* v) { return bind(i, std::string(v)); }
    Stmt& bind(int i, const std::optional<double>& v);
    Stmt& bind(int i, const std::optional<int>& v);
    Stmt& bind_null(int i);
    /// Binds the next parameter (1, 2, … since construction or reset()).
    template <class T>
    Stmt& add(const T& v) {
        const int i = next_++;
        return bind(i, v);
    }

    /// Steps once: true while a row is available.
    bool step();
    /// Steps to completion (for statements without rows).
    void run();
    void reset();

    std::int64_t int64(int col) const;
    double real(int col) const;
    std::string text(int col) const;
    std::optional<double> opt_real(int col) const;
    std::optional<int> opt_int(int col) const;
    bool is_null(int col) const;

private:
    sqlite3* db_;
    sqlite3_stmt* s_ = nullptr;
    int next_ = 1;
};

/// Runs SQL without parameters (schema scripts, PRAGMAs whose values are constants of the program).
void exec(sqlite3* db, const char* sql);

}  // namespace binnacle::detail
