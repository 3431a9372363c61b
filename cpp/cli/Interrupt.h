#pragma once
// Ctrl-C during a solve: the first SIGINT sets a flag that the progress
// callback turns into a clean stop (the best plan so far is printed with
// "interrupted": true, then the exit status is 130). A second SIGINT within
// a second of the first is ignored, so that the first's output is printed
// (`timeout -s INT` and some terminals send two); a later one exits at once
// with status 130.

namespace missionplan::cli {

/// Installs the SIGINT handler and clears the flag.
void installInterruptHandler();
/// Restores the default SIGINT action.
void removeInterruptHandler();
/// Whether Ctrl-C was pressed since installInterruptHandler().
bool interruptRequested() noexcept;

}  // namespace missionplan::cli
