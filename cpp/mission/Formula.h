#pragma once
// A task's formula as a tree, read off its compiled postfix program, and the
// formula that is left of a task once some of its sites have been visited.
// The one place the mission layer turns a program back into operators and
// operands: Python reads tasks through it (bindings), never by re-parsing the
// postfix text.

#include <cstdint>
#include <string>
#include <vector>

namespace missionplan {

class Task;

/// A formula over sites: atoms ("eventually visit site s"), `!`, `&`, `|`,
/// `atleast(k, ...)` and the constants true and false. Stored flat, operands
/// before the node they feed (so walking it never recurses, however deep a
/// chain `a & b & c & ...` nests). Folding may leave nodes no longer
/// reachable from the root; walk from root().
class Formula {
public:
    enum class Kind : std::uint8_t { Atom, Not, And, Or, AtLeast, Const };

    struct Node {
        Kind kind;
        /// Atom: the site index. AtLeast: the threshold k. Const: 1 (true) or 0 (false).
        int value = 0;
        /// The operands: operandsBegin(i) .. operandsEnd(i), node indices.
        int first = 0;
        int count = 0;
    };

    /// The task's program as a tree, exactly as compiled: one two-operand
    /// And or Or node per `&` or `|` of the program, `atleast` with its m
    /// operands, atoms by site index.
    static Formula of(const Task& task);

    /// What is left of `task` once the local atoms with seen[i] != 0 have
    /// been visited in the current segment: each of them replaced by true and
    /// the constants folded away (`x & true` is x, `x | true` is true,
    /// `!true` is false, `atleast(k, ...)` loses its true operands and k
    /// drops by as many; it becomes `|` at k = 1, `&` at k = its number of
    /// operands, the operand itself when one is left). Atoms are monotone, so
    /// this is exact: the task holds on the seen atoms plus later visits iff
    /// the residual holds on the later visits. `seen` may be empty (nothing
    /// seen: only constants are folded).
    static Formula residual(const Task& task, const std::vector<std::uint8_t>& seen);

    int root() const noexcept { return root_; }
    int size() const noexcept { return static_cast<int>(nodes_.size()); }
    const Node& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }
    const int* operandsBegin(int i) const noexcept {
        return operands_.data() + nodes_[static_cast<std::size_t>(i)].first;
    }
    const int* operandsEnd(int i) const noexcept {
        const Node& n = nodes_[static_cast<std::size_t>(i)];
        return operands_.data() + n.first + n.count;
    }

    /// Whether the whole formula is the constant true (false).
    bool isTrue() const noexcept { return isConst(1); }
    bool isFalse() const noexcept { return isConst(0); }

    /// Node i's subformula in the mission language, fully parenthesised, e.g.
    /// "((<>A1 & <>A2) | !<>L)", "atleast(2, <>A, <>B, <>C)", "true".
    /// Compiling it gives back the same program (for a formula of()).
    std::string text(const std::vector<std::string>& siteNames, int node) const;
    std::string text(const std::vector<std::string>& siteNames) const { return text(siteNames, root()); }

private:
    std::vector<Node> nodes_;
    std::vector<int> operands_;

    int root_ = -1;

    bool isConst(int v) const noexcept {
        return root_ >= 0 && node(root_).kind == Kind::Const && node(root_).value == v;
    }
    static Formula build(const Task& task, const std::vector<std::uint8_t>* seen);
    int add(Kind kind, int value, const int* first, const int* last);
};

}  // namespace missionplan
