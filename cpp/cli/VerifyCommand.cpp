#include "cli/VerifyCommand.h"

#include "cli/Output.h"
#include "common/Error.h"
#include "common/Suggest.h"
#include "mission/Verifier.h"
#include "problem/ProblemIO.h"

namespace missionplan::cli {

VerifyCommand::VerifyCommand(CLI::App& app) {
    cmd_ = app.add_subcommand("verify", "Check a plan against a problem's mission; print the verification JSON");
    cmd_->add_option("PROBLEM", path_, "Problem file (JSON, schema missionplan.problem/1)")->required();
    cmd_->add_option("SITE", plan_, "The plan: site names in the order visited")->required();
}

int VerifyCommand::run() {
    const Problem problem = readProblemFile(path_);
    printWarnings(problem);

    std::vector<int> plan;
    plan.reserve(plan_.size());
    for (std::size_t i = 0; i < plan_.size(); ++i) {
        const int s = problem.siteIndex(plan_[i]);
        if (s < 0)
            throw InputError("SITE " + std::to_string(i + 1), "unknown site '" + plan_[i] + "' (not in " + path_ +
                                                                  "'s \"sites\")" +
                                                                  didYouMean(plan_[i], problem.sites()));
        plan.push_back(s);
    }

    Verifier verifier(problem.mission(), problem.costs());
    const Verification v = verifier.verify(plan);

    nlohmann::ordered_json out;
    out["valid"] = v.valid;
    out["cost"] = v.valid ? nlohmann::ordered_json(v.cost) : nlohmann::ordered_json(nullptr);
    out["tasks_completed"] = v.tasksCompleted;
    nlohmann::ordered_json completion = nlohmann::ordered_json::array();
    for (long c : v.completion)
        completion.push_back(c < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(c));
    out["completion"] = std::move(completion);
    // The trimmed plan (up to v_k) when valid; the plan as given otherwise.
    if (v.valid) plan.resize(v.length);
    out["plan"] = problem.names(plan);
    printJson(out);
    return kExitOk;
}

}  // namespace missionplan::cli
