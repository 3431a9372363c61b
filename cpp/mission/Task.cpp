#include "mission/Task.h"

#include <algorithm>
#include <stdexcept>

namespace missionplan {

Task::Task(std::vector<Instr> program, std::vector<int> atoms, std::string text)
    : program_(std::move(program)), atoms_(std::move(atoms)), text_(std::move(text)) {
    // Check the program is well formed: every operator finds its operands and
    // exactly one value is left. The compiler guarantees it; this guards
    // programs built by hand (tests, bindings).
    long depth = 0;
    for (const Instr& in : program_) {
        switch (in.op) {
            case Op::Atom:
                if (in.a < 0 || in.a >= numAtoms()) throw std::invalid_argument("task: atom index out of range");
                ++depth;
                break;
            case Op::Const:
                ++depth;
                break;
            case Op::Not:
                if (depth < 1) throw std::invalid_argument("task: malformed postfix program");
                break;
            case Op::And:
            case Op::Or:
                if (depth < 2) throw std::invalid_argument("task: malformed postfix program");
                --depth;
                break;
            case Op::AtLeast:
                if (in.b < 1 || depth < in.b) throw std::invalid_argument("task: malformed postfix program");
                depth -= in.b - 1;
                break;
        }
    }
    if (depth != 1) throw std::invalid_argument("task: malformed postfix program");
    std::vector<std::uint8_t> none(atoms_.size(), 0);
    trueOnEmpty_ = evaluate(none);
    buildCircuit();
}

void Task::buildCircuit() {
    // Phase 1: the postfix program as a tree, flattening chains of And (Or)
    // into one n-ary node. Leaves are atoms (kind Atom, `a` = local index).
    struct Node {
        Op kind;
        int k = 0;  // AtLeast threshold; Const value
        std::vector<int> kids;
    };
    std::vector<Node> nodes;
    std::vector<int> stack;
    for (const Instr& in : program_) {
        switch (in.op) {
            case Op::Atom:
            case Op::Const:
                nodes.push_back({in.op, in.a, {}});
                stack.push_back(static_cast<int>(nodes.size()) - 1);
                break;
            case Op::Not: {
                int x = stack.back();
                stack.back() = static_cast<int>(nodes.size());
                nodes.push_back({Op::Not, 0, {x}});
                break;
            }
            case Op::And:
            case Op::Or: {
                const int r = stack.back();
                stack.pop_back();
                const int l = stack.back();
                // Every node has one parent, so a flattened child's list is
                // moved, never copied: a chain `a | b | c | ...` of m operands
                // (postfix `a b | c | ...`) costs O(m), not O(m^2) time and memory.
                Node& left = nodes[static_cast<std::size_t>(l)];
                Node& right = nodes[static_cast<std::size_t>(r)];
                Node n{in.op, 0, {}};
                if (left.kind == in.op) {
                    n.kids = std::move(left.kids);
                    left.kids.clear();
                } else if (right.kind == in.op) {
                    // Only parentheses make a right-nested chain, and they
                    // nest at most limits::kMaxMissionNesting deep.
                    n.kids = std::move(right.kids);
                    right.kids.clear();
                    n.kids.insert(n.kids.begin(), l);
                    stack.back() = static_cast<int>(nodes.size());
                    nodes.push_back(std::move(n));
                    break;
                } else {
                    n.kids.push_back(l);
                }
                if (right.kind == in.op) {
                    n.kids.insert(n.kids.end(), right.kids.begin(), right.kids.end());
                    right.kids.clear();
                    right.kids.shrink_to_fit();
                } else {
                    n.kids.push_back(r);
                }
                stack.back() = static_cast<int>(nodes.size());
                nodes.push_back(std::move(n));
                break;
            }
            case Op::AtLeast: {
                Node n{Op::AtLeast, in.a, {}};
                n.kids.assign(stack.end() - in.b, stack.end());
                stack.resize(stack.size() - static_cast<std::size_t>(in.b));
                stack.push_back(static_cast<int>(nodes.size()));
                nodes.push_back(std::move(n));
                break;
            }
        }
    }
    const int root = stack.back();
    if (nodes[static_cast<std::size_t>(root)].kind == Op::Atom) {
        rootAtom_ = nodes[static_cast<std::size_t>(root)].k;
        atomGateStart_.assign(atoms_.size() + 1, 0);
        return;
    }

    // Phase 2: number the reachable non-atom nodes in post-order (inputs
    // before the gate they feed) and record each atom's gates.
    std::vector<int> gateOf(nodes.size(), -1);
    std::vector<std::pair<int, int>> atomEdges;    // (atom, gate)
    std::vector<int> atomMark(atoms_.size(), -1);  // the last gate each atom was added to
    std::vector<std::pair<int, std::size_t>> work{{root, 0}};
    while (!work.empty()) {
        auto& [id, next] = work.back();
        const Node& n = nodes[static_cast<std::size_t>(id)];
        if (next < n.kids.size()) {
            int kid = n.kids[next++];
            if (nodes[static_cast<std::size_t>(kid)].kind != Op::Atom) work.push_back({kid, 0});
            continue;
        }
        const int gi = static_cast<int>(gates_.size());
        gateOf[static_cast<std::size_t>(id)] = gi;
        // An atom named twice under one And or Or counts once (a | a is a),
        // so `a | a | ... | a` is one gate of one input. Under atleast the
        // multiplicity is part of the meaning and stays.
        const bool idempotent = n.kind == Op::And || n.kind == Op::Or;
        int inputs = 0;
        for (int kid : n.kids) {
            const Node& kn = nodes[static_cast<std::size_t>(kid)];
            if (kn.kind == Op::Atom) {
                int& mark = atomMark[static_cast<std::size_t>(kn.k)];
                if (idempotent && mark == gi) continue;
                mark = gi;
                atomEdges.push_back({kn.k, gi});
            } else {
                gates_[static_cast<std::size_t>(gateOf[static_cast<std::size_t>(kid)])].parent = gi;
            }
            ++inputs;
        }
        Gate g;
        switch (n.kind) {
            case Op::And:
                g.threshold = inputs;
                break;
            case Op::Or:
                g.threshold = 1;
                break;
            case Op::AtLeast:
                g.threshold = n.k;
                break;
            case Op::Not:
                g.threshold = 1;
                g.negate = true;
                break;
            case Op::Const:
                g.threshold = n.k ? 0 : 1;
                break;
            case Op::Atom:
                break;
        }
        gates_.push_back(g);
        work.pop_back();
    }
    rootGate_ = gateOf[static_cast<std::size_t>(root)];
    // Values on the empty segment, inputs first (post-order).
    for (Gate& g : gates_) {
        g.initialValue = g.negate ? g.initialCount < g.threshold : g.initialCount >= g.threshold;
        if (g.initialValue && g.parent >= 0) ++gates_[static_cast<std::size_t>(g.parent)].initialCount;
    }
    std::stable_sort(atomEdges.begin(), atomEdges.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    atomGateStart_.assign(atoms_.size() + 1, 0);
    for (const auto& e : atomEdges) ++atomGateStart_[static_cast<std::size_t>(e.first) + 1];
    for (std::size_t a = 0; a < atoms_.size(); ++a) atomGateStart_[a + 1] += atomGateStart_[a];
    for (const auto& e : atomEdges) atomGates_.push_back(e.second);
}

bool Task::evaluate(const std::vector<std::uint8_t>& seen) const {
    std::vector<std::uint8_t> stack(program_.size() + 1);
    return evaluate(seen.data(), stack.data());
}

int Task::evaluate3(const std::uint8_t* value, std::uint8_t* stack) const noexcept {
    return interpret<KleeneLogic>([value](int a) noexcept { return value[a]; }, stack);
}

namespace {

// Depth-first search for a satisfying completion of a partial assignment,
// pruned by three-valued evaluation. Exponential only in the worst case;
// formulas of a few dozen atoms resolve at once in practice.
bool completes(const Task& task, std::vector<std::uint8_t>& value, std::size_t next, std::vector<std::uint8_t>& stack) {
    int v = task.evaluate3(value.data(), stack.data());
    if (v != 2) return v == 1;
    while (next < value.size() && value[next] != 2) ++next;
    if (next == value.size()) return false;  // unreachable: no unknowns yet value unknown
    for (std::uint8_t choice : {std::uint8_t{1}, std::uint8_t{0}}) {
        value[next] = choice;
        if (completes(task, value, next + 1, stack)) {
            value[next] = 2;
            return true;
        }
    }
    value[next] = 2;
    return false;
}

}  // namespace

bool Task::satisfiable(const std::vector<std::uint8_t>& forcedFalse) const {
    std::vector<std::uint8_t> none(atoms_.size(), 0);
    return canStillHold(none, forcedFalse);
}

bool Task::canStillHold(const std::vector<std::uint8_t>& seen, const std::vector<std::uint8_t>& forcedFalse) const {
    std::vector<std::uint8_t> value(atoms_.size());
    for (std::size_t i = 0; i < atoms_.size(); ++i)
        value[i] = seen[i] ? 1 : (!forcedFalse.empty() && forcedFalse[i] ? 0 : 2);
    std::vector<std::uint8_t> stack(program_.size() + 1);
    return completes(*this, value, 0, stack);
}

std::string Task::postfixString(const std::vector<std::string>& siteNames) const {
    std::string s;
    for (const Instr& in : program_) {
        if (!s.empty()) s += ' ';
        switch (in.op) {
            case Op::Atom: {
                int site = atoms_[static_cast<std::size_t>(in.a)];
                s += site >= 0 && static_cast<std::size_t>(site) < siteNames.size()
                         ? siteNames[static_cast<std::size_t>(site)]
                         : "#" + std::to_string(site);
                break;
            }
            case Op::Const:
                s += in.a ? "true" : "false";
                break;
            case Op::Not:
                s += '!';
                break;
            case Op::And:
                s += '&';
                break;
            case Op::Or:
                s += '|';
                break;
            case Op::AtLeast:
                s += "atleast(" + std::to_string(in.a) + "," + std::to_string(in.b) + ")";
                break;
        }
    }
    return s;
}

}  // namespace missionplan
