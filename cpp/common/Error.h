#pragma once
// Exceptions for bad input. Everything a user can get wrong is reported as an
// InputError naming the field (a JSON field, "mission", a flag) and the reason;
// pybind11 turns it into ValueError, the command lines into exit status 2.

#include <stdexcept>
#include <string>

namespace missionplan {

/// Bad user input. what() is "<field>: <reason>".
class InputError : public std::invalid_argument {
public:
    InputError(std::string field, std::string reason)
        : std::invalid_argument(field.empty() ? reason : field + ": " + reason),
          field_(std::move(field)),
          reason_(std::move(reason)) {}

    /// Where the problem is, e.g. "costs[2][1]" or "mission".
    const std::string& field() const noexcept { return field_; }
    /// Why it is wrong, without the field.
    const std::string& reason() const noexcept { return reason_; }

private:
    std::string field_;
    std::string reason_;
};

/// A syntax or name error in a mission formula. column() is 1-based and
/// counts characters (code points) of the mission text.
class SyntaxError : public InputError {
public:
    SyntaxError(int column, const std::string& reason, std::string field = "mission")
        : InputError(std::move(field), "column " + std::to_string(column) + ": " + reason), column_(column) {}

    int column() const noexcept { return column_; }

private:
    int column_;
};

/// A search gave up because it hit a configured limit (states, memory).
class LimitReached : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace missionplan
