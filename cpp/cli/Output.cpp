#include "cli/Output.h"

#include <cerrno>
#include <cstring>
#include <iostream>

#include "common/Error.h"

namespace missionplan::cli {

void printJson(const nlohmann::ordered_json& j) {
    // `replace` so that a stray invalid UTF-8 byte can never turn into an exception here.
    errno = 0;
    std::cout << j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << '\n' << std::flush;
    // A full disk or `> /dev/full` is lost output, not success.
    if (!std::cout) {
        const int err = errno;
        std::cout.clear();
        throw InputError("stdout",
                         std::string("cannot write the output: ") + (err != 0 ? std::strerror(err) : "write failed"));
    }
}

void printWarnings(const Problem& problem) {
    // The compiler's warnings give a column of the mission text.
    for (const std::string& w : problem.mission().warnings())
        std::cerr << "missionplan-cli: warning: mission: " << w << '\n';
    std::cerr << std::flush;
}

void printError(const std::string& message) {
    std::cerr << "missionplan-cli: error: " << message << '\n' << std::flush;
}

}  // namespace missionplan::cli
