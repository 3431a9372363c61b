#pragma once
// What the command line prints: JSON on stdout, warnings and errors on stderr.

#include <string>

#include <nlohmann/json.hpp>

#include "problem/Problem.h"

namespace missionplan::cli {

/// Exit statuses.
inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;  ///< a bug or an unexpected failure
inline constexpr int kExitBadInput = 2;  ///< any bad flag, file, JSON or field
/// Stopped by Ctrl-C (after printing the best plan so far, "interrupted": true).
inline constexpr int kExitInterrupted = 130;

/// Prints `j` on stdout, indented by 2, followed by a newline. Throws
/// InputError("stdout", ...) when the write fails (exit status 2).
void printJson(const nlohmann::ordered_json& j);

/// Prints the mission compiler's warnings on stderr, each as
/// "missionplan-cli: warning: mission: ...".
void printWarnings(const Problem& problem);

/// Prints "missionplan-cli: error: <message>" on stderr.
void printError(const std::string& message);

}  // namespace missionplan::cli
