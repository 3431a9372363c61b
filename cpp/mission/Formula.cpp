#include "mission/Formula.h"

#include <utility>

#include "mission/Task.h"

namespace missionplan {

int Formula::add(Kind kind, int value, const int* first, const int* last) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back({kind, value, static_cast<int>(operands_.size()), static_cast<int>(last - first)});
    operands_.insert(operands_.end(), first, last);
    return id;
}

Formula Formula::of(const Task& task) { return build(task, nullptr); }

Formula Formula::residual(const Task& task, const std::vector<std::uint8_t>& seen) { return build(task, &seen); }

Formula Formula::build(const Task& task, const std::vector<std::uint8_t>* seen) {
    // One pass over the program with a stack of node ids, as the program is
    // evaluated; with `seen`, constants are folded on the way.
    Formula f;
    f.nodes_.reserve(task.program().size());
    std::vector<int> stack;
    const bool fold = seen != nullptr;
    auto constant = [&f](int id) { return f.nodes_[static_cast<std::size_t>(id)].kind == Kind::Const; };
    auto valueOf = [&f](int id) { return f.nodes_[static_cast<std::size_t>(id)].value; };
    int trueId = -1, falseId = -1;  // shared constant nodes
    auto konst = [&](bool v) {
        int& id = v ? trueId : falseId;
        if (id < 0) id = f.add(Kind::Const, v ? 1 : 0, nullptr, nullptr);
        return id;
    };
    for (const Instr& in : task.program()) {
        switch (in.op) {
            case Op::Atom: {
                const auto a = static_cast<std::size_t>(in.a);
                if (fold && a < seen->size() && (*seen)[a])
                    stack.push_back(konst(true));
                else
                    stack.push_back(f.add(Kind::Atom, task.atoms()[a], nullptr, nullptr));
                break;
            }
            case Op::Const:
                stack.push_back(fold ? konst(in.a != 0) : f.add(Kind::Const, in.a ? 1 : 0, nullptr, nullptr));
                break;
            case Op::Not: {
                const int x = stack.back();
                stack.back() = fold && constant(x) ? konst(valueOf(x) == 0) : f.add(Kind::Not, 0, &x, &x + 1);
                break;
            }
            case Op::And:
            case Op::Or: {
                const int b = stack.back();
                stack.pop_back();
                const int a = stack.back();
                const int absorbing = in.op == Op::And ? 0 : 1;
                if (fold && ((constant(a) && valueOf(a) == absorbing) || (constant(b) && valueOf(b) == absorbing))) {
                    stack.back() = konst(absorbing != 0);
                } else if (fold && constant(a)) {
                    stack.back() = b;  // the neutral constant
                } else if (fold && constant(b)) {
                    stack.back() = a;
                } else {
                    const int ops[2] = {a, b};
                    stack.back() = f.add(in.op == Op::And ? Kind::And : Kind::Or, 0, ops, ops + 2);
                }
                break;
            }
            case Op::AtLeast: {
                std::vector<int> ops(stack.end() - in.b, stack.end());
                stack.resize(stack.size() - static_cast<std::size_t>(in.b));
                if (!fold) {
                    stack.push_back(f.add(Kind::AtLeast, in.a, ops.data(), ops.data() + ops.size()));
                    break;
                }
                int k = in.a;
                std::vector<int> rest;
                for (int x : ops) {
                    if (!constant(x))
                        rest.push_back(x);
                    else if (valueOf(x))
                        --k;
                }
                const int m = static_cast<int>(rest.size());
                const int* r0 = rest.data();
                if (k <= 0)
                    stack.push_back(konst(true));
                else if (k > m)
                    stack.push_back(konst(false));
                else if (m == 1)
                    stack.push_back(rest[0]);
                else if (k == 1)
                    stack.push_back(f.add(Kind::Or, 0, r0, r0 + m));
                else if (k == m)
                    stack.push_back(f.add(Kind::And, 0, r0, r0 + m));
                else
                    stack.push_back(f.add(Kind::AtLeast, k, r0, r0 + m));
                break;
            }
        }
    }
    f.root_ = stack.back();
    return f;
}

std::string Formula::text(const std::vector<std::string>& siteNames, int node) const {
    // Depth first with an explicit stack: (node, operands written so far).
    std::string out;
    std::vector<std::pair<int, int>> work{{node, 0}};
    while (!work.empty()) {
        auto& [id, next] = work.back();
        const Node& n = nodes_[static_cast<std::size_t>(id)];
        const char* sep = n.kind == Kind::And ? " & " : n.kind == Kind::Or ? " | " : ", ";
        if (next == 0) {
            switch (n.kind) {
                case Kind::Atom: {
                    const auto s = static_cast<std::size_t>(n.value);
                    out += "<>";
                    out += s < siteNames.size() ? siteNames[s] : "#" + std::to_string(n.value);
                    work.pop_back();
                    continue;
                }
                case Kind::Const:
                    out += n.value ? "true" : "false";
                    work.pop_back();
                    continue;
                case Kind::Not:
                    // `!atleast(...)` would not parse as a negation of the whole call.
                    out += nodes_[static_cast<std::size_t>(operands_[static_cast<std::size_t>(n.first)])].kind ==
                                   Kind::AtLeast
                               ? "!("
                               : "!";
                    break;
                case Kind::And:
                case Kind::Or:
                    out += '(';
                    break;
                case Kind::AtLeast:
                    out += "atleast(" + std::to_string(n.value) + ", ";
                    break;
            }
        } else if (next == n.count) {
            if (n.kind != Kind::Not ||
                nodes_[static_cast<std::size_t>(operands_[static_cast<std::size_t>(n.first)])].kind == Kind::AtLeast)
                out += ')';
            work.pop_back();
            continue;
        } else {
            out += sep;
        }
        const int child = operands_[static_cast<std::size_t>(n.first + next)];
        ++next;
        work.push_back({child, 0});
    }
    return out;
}

}  // namespace missionplan
