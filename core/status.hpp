// core/status: the one error type of the Canopy library.
//
// Library code never aborts and never throws on bad input: it returns an
// Error (or a Result<T> holding one) that names where the problem is (file,
// line, column, field) and what was wrong, so the CLI can print one line and
// map it to an exit code. Callers decide what a failure means; the library
// only describes it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace canopy {

// What kind of failure, so a front end can choose an exit code without
// parsing the message.
enum class ErrorKind {
    InvalidInput,  // a file or argument is malformed
    LimitExceeded, // a documented limit was passed (see each module's limits.hpp)
    Unsupported,   // well-formed, but not something Canopy reads
    Io,            // the file system refused (missing file, read-only folder, ...)
    Internal,      // a bug in Canopy; please report
    Cancelled,     // the caller asked the work to stop (scene::RenderOptions::cancel, progress)
};

struct Error {
    ErrorKind kind = ErrorKind::InvalidInput;
    std::string message; // what was wrong, without the location
    std::string file;    // empty when the input is not a file
    int line = 0;        // 1-based; 0 = unknown
    int column = 0;      // 1-based; 0 = unknown

    // "file:line:column: message", leaving out the parts that are unknown.
    std::string to_string() const {
        std::string s;
        if (!file.empty()) {
            s += file;
            if (line > 0) {
                s += ':' + std::to_string(line);
                if (column > 0) s += ':' + std::to_string(column);
            }
            s += ": ";
        }
        return s + message;
    }
};

inline Error make_error(ErrorKind kind, std::string message, std::string file = {}, int line = 0,
                        int column = 0) {
    return Error{kind, std::move(message), std::move(file), line, column};
}

// Status: success, or an Error.
class [[nodiscard]] Status {
  public:
    Status() = default;
    Status(Error e) : error_(std::move(e)) {}
    bool ok() const { return !error_.has_value(); }
    explicit operator bool() const { return ok(); }
    const Error& error() const { return *error_; }

  private:
    std::optional<Error> error_;
};

// Result<T>: a value, or an Error.
template <typename T>
class [[nodiscard]] Result {
  public:
    Result(T value) : v_(std::move(value)) {}
    Result(Error e) : v_(std::move(e)) {}
    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }
    T& value() & { return std::get<0>(v_); }
    const T& value() const& { return std::get<0>(v_); }
    T&& value() && { return std::get<0>(std::move(v_)); }
    T* operator->() { return &std::get<0>(v_); }
    const T* operator->() const { return &std::get<0>(v_); }
    T& operator*() & { return std::get<0>(v_); }
    const T& operator*() const& { return std::get<0>(v_); }
    const Error& error() const { return std::get<1>(v_); }
    Status status() const { return ok() ? Status() : Status(error()); }

  private:
    std::variant<T, Error> v_;
};

} // namespace canopy
