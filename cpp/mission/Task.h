#pragma once
// One task of a mission: a Boolean formula over "eventually visit site X",
// compiled to a postfix program (the paper's Algorithm 1).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace missionplan {

/// Postfix opcodes. Atom pushes seen[a]; Not pops one; And/Or pop two;
/// AtLeast pops b operands and pushes (number true >= a); Const pushes a != 0.
enum class Op : std::uint8_t { Atom, Not, And, Or, AtLeast, Const };

/// One postfix instruction. For Atom, `a` is the task-local atom index.
struct Instr {
    Op op;
    int a = 0;
    int b = 0;
    bool operator==(const Instr& o) const { return op == o.op && a == o.a && b == o.b; }
};

/// The postfix interpreter's two logics (Task::interpret). Values are bytes.
/// Boolean: 0 false, 1 true.
struct BooleanLogic {
    static std::uint8_t negate(std::uint8_t v) noexcept { return !v; }
    static std::uint8_t both(std::uint8_t l, std::uint8_t r) noexcept { return l & r; }
    static std::uint8_t either(std::uint8_t l, std::uint8_t r) noexcept { return l | r; }
    /// atleast(k, ...): the operands counted one by one, then whether at
    /// least k are true.
    struct Count {
        int yes = 0;
        void add(std::uint8_t v) noexcept { yes += v; }
        std::uint8_t atLeast(int k) const noexcept { return yes >= k ? 1 : 0; }
    };
};

/// Kleene's three-valued logic: 0 false, 1 true, 2 unknown.
struct KleeneLogic {
    static std::uint8_t negate(std::uint8_t v) noexcept { return v == 2 ? 2 : static_cast<std::uint8_t>(1 - v); }
    static std::uint8_t both(std::uint8_t l, std::uint8_t r) noexcept {
        return (l == 0 || r == 0) ? 0 : (l == 1 && r == 1) ? 1 : 2;
    }
    static std::uint8_t either(std::uint8_t l, std::uint8_t r) noexcept {
        return (l == 1 || r == 1) ? 1 : (l == 0 && r == 0) ? 0 : 2;
    }
    /// atleast(k, ...): true when at least k operands are true, false when
    /// fewer than k can be, else unknown.
    struct Count {
        int yes = 0, unknown = 0;
        void add(std::uint8_t v) noexcept {
            yes += v == 1;
            unknown += v == 2;
        }
        std::uint8_t atLeast(int k) const noexcept { return yes >= k ? 1 : (yes + unknown < k ? 0 : 2); }
    };
};

/// One gate of a task's circuit: true iff (count of true inputs >= threshold),
/// or the opposite when `negate`. And over n inputs has threshold n, Or 1,
/// atleast(k, ...) k, Not is a negated gate of threshold 1 over one input.
struct Gate {
    int parent = -1;  ///< the gate this one feeds, -1 for the root
    int threshold = 1;
    bool negate = false;
    bool initialValue = false;  ///< value on the empty segment
    int initialCount = 0;       ///< true inputs on the empty segment
};

/// A task: its postfix program, the distinct sites it names (its atoms) and
/// whether it already holds on the empty segment (then it is done at once).
class Task {
public:
    Task() = default;
    /// `atoms[i]` is the site index of local atom i; the program refers to
    /// atoms by local index. `text` is the task's source, for messages.
    Task(std::vector<Instr> program, std::vector<int> atoms, std::string text);

    const std::vector<Instr>& program() const noexcept { return program_; }
    /// Site index of each local atom, in order of first appearance.
    const std::vector<int>& atoms() const noexcept { return atoms_; }
    int numAtoms() const noexcept { return static_cast<int>(atoms_.size()); }
    const std::string& text() const noexcept { return text_; }
    /// Where the task was written, for messages: the 1-based column of its
    /// first character in the mission text and of each local atom's first
    /// occurrence (set by the compiler; 0 and empty for tasks built by hand).
    int column() const noexcept { return column_; }
    const std::vector<int>& atomColumns() const noexcept { return atomColumns_; }
    void setColumns(int column, std::vector<int> atomColumns) {
        column_ = column;
        atomColumns_ = std::move(atomColumns);
    }
    bool trueOnEmpty() const noexcept { return trueOnEmpty_; }

    /// Truth of the task on a segment in which exactly the local atoms with
    /// seen[i] != 0 occur. `stack` must hold at least program().size() bools.
    bool evaluate(const std::uint8_t* seen, std::uint8_t* stack) const noexcept {
        return evaluateWith([seen](int a) noexcept { return seen[a] != 0; }, stack);
    }
    /// Truth of the task on a segment in which local atom a occurs iff
    /// seen(a) (interpret() in BooleanLogic; evaluate() and the exact solvers'
    /// product states read their atoms through it). `stack` must hold at
    /// least program().size() bytes. A template so that the caller's way of
    /// storing the seen atoms (bytes, a bitset) is inlined.
    template <class Seen>
    bool evaluateWith(const Seen& seen, std::uint8_t* stack) const noexcept;
    /// Convenience overload that allocates its own stack.
    bool evaluate(const std::vector<std::uint8_t>& seen) const;

    /// Three-valued evaluation (interpret() in KleeneLogic): value[i] is 0
    /// (false), 1 (true) or 2 (unknown). Returns 0, 1 or 2. Used by the
    /// satisfiability check and search pruning.
    int evaluate3(const std::uint8_t* value, std::uint8_t* stack) const noexcept;

    /// The postfix interpreter, the only one: runs the program in `Logic`
    /// (BooleanLogic, KleeneLogic), atom a's value being value(a), and
    /// returns the task's value. `stack` must hold at least program().size()
    /// bytes.
    template <class Logic, class Value>
    std::uint8_t interpret(const Value& value, std::uint8_t* stack) const noexcept;

    /// Whether some assignment of the atoms makes the task true, given that
    /// atoms with forcedFalse[i] != 0 must stay false (globally avoided sites).
    bool satisfiable(const std::vector<std::uint8_t>& forcedFalse) const;

    /// Whether the task can still become true from the atoms `seen` (adding
    /// atoms only, never removing, and never adding forced-false ones).
    bool canStillHold(const std::vector<std::uint8_t>& seen, const std::vector<std::uint8_t>& forcedFalse) const;

    /// The task as a circuit of n-ary threshold gates, with chains of one
    /// associative operator flattened (a & b & c is one gate of three inputs).
    /// The incremental verifier updates only the gates above a newly seen
    /// atom, so a conjunction of m sites costs O(m) per segment, not O(m^2).
    const std::vector<Gate>& gates() const noexcept { return gates_; }
    /// The gates local atom `a` feeds (with multiplicity).
    const int* atomGatesBegin(int a) const noexcept {
        return atomGates_.data() + atomGateStart_[static_cast<std::size_t>(a)];
    }
    const int* atomGatesEnd(int a) const noexcept {
        return atomGates_.data() + atomGateStart_[static_cast<std::size_t>(a) + 1];
    }
    /// The root gate, or -1 when the whole task is one atom (then rootAtom()).
    int rootGate() const noexcept { return rootGate_; }
    int rootAtom() const noexcept { return rootAtom_; }

    /// Postfix program as readable text, e.g. "A1 A2 | R1 &" (for tests and --explain).
    std::string postfixString(const std::vector<std::string>& siteNames) const;

private:
    std::vector<Instr> program_;
    std::vector<int> atoms_;
    std::string text_;
    int column_ = 0;
    std::vector<int> atomColumns_;
    bool trueOnEmpty_ = false;
    std::vector<Gate> gates_;
    std::vector<int> atomGateStart_;
    std::vector<int> atomGates_;
    int rootGate_ = -1;
    int rootAtom_ = -1;

    void buildCircuit();
};

// Always inlined: the exact solvers call it for every product state, and an
// out-of-line call measured 3-5% slower there (issue 13's "keeps its speed").
template <class Logic, class Value>
[[gnu::always_inline]] inline std::uint8_t Task::interpret(const Value& value, std::uint8_t* stack) const noexcept {
    std::size_t sp = 0;
    for (const Instr& in : program_) {
        switch (in.op) {
            case Op::Atom:
                stack[sp++] = value(in.a);
                break;
            case Op::Const:
                stack[sp++] = in.a ? 1 : 0;
                break;
            case Op::Not:
                stack[sp - 1] = Logic::negate(stack[sp - 1]);
                break;
            case Op::And:
                --sp;
                stack[sp - 1] = Logic::both(stack[sp - 1], stack[sp]);
                break;
            case Op::Or:
                --sp;
                stack[sp - 1] = Logic::either(stack[sp - 1], stack[sp]);
                break;
            case Op::AtLeast: {
                typename Logic::Count count;
                for (int i = 0; i < in.b; ++i) count.add(stack[--sp]);
                stack[sp++] = count.atLeast(in.a);
                break;
            }
        }
    }
    return stack[0];
}

template <class Seen>
[[gnu::always_inline]] inline bool Task::evaluateWith(const Seen& seen, std::uint8_t* stack) const noexcept {
    return interpret<BooleanLogic>([&seen](int a) noexcept -> std::uint8_t { return seen(a) ? 1 : 0; }, stack) != 0;
}

}  // namespace missionplan
