#pragma once
// Shunting-yard parser (the paper's Algorithm 1) from tokens to a small
// syntax tree, one root per `;`/`then`-separated segment. Iterative: no
// recursion on the input's nesting. Internal to the compiler.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/Limits.h"
#include "mission/Lexer.h"
#include "mission/SiteTable.h"

namespace missionplan::language {

/// Deepest nesting of parentheses and atleast(...) accepted.
inline constexpr int kMaxNesting = limits::kMaxMissionNesting;

enum class NodeKind : std::uint8_t {
    Atom,     // `a`, `<>a`, `F a`, `◇a`
    Not,      // one child
    And,      // n-ary: an unparenthesised chain a & b & c, evaluated left to right
    Or,       // n-ary, likewise
    AtLeast,  // atleast(k, children...)
    Next,     // `<>(...)` on a parenthesised group: opens the next task (nested form)
    Always,   // `G e`, `[] e`, `always e`: only `G !a` (avoid a) has a meaning; see AvoidClauses.h
};

/// What to write instead of a temporal operator the language lacks.
extern const char* const kTemporalInstead;

/// Most postfix instructions one task may expand to (`<->` copies its operands).
constexpr std::uint64_t kMaxExpandedSize = 1u << 22;

struct Node {
    explicit Node(NodeKind k) : kind(k) {}
    NodeKind kind;
    int site = -1;   // Atom: site index
    int k = 0;       // AtLeast: the count
    int token = -1;  // Atom: name; Not/Next: operator; And/Or: first operator; AtLeast: the word
    std::vector<int> children;
    std::vector<int> ops;            // And/Or: operator token between children[i] and children[i + 1]
    int parens = 0;                  // parentheses directly around this node
    bool derived = false;            // built from `->` or `<->` (no mixed-precedence warning; not a chain to extend)
    std::uint64_t size = 1;          // postfix instructions the node expands to
    std::size_t begin = 0, end = 0;  // source bytes, with the node's own parentheses
    std::size_t innerBegin = 0, innerEnd = 0;  // without them
};

struct Segment {
    int root;
    int firstToken;  // first token of the segment
    int separator;   // the `;`/`then` token that ends it, or the End token
};

struct Ast {
    std::vector<Node> nodes;
    std::vector<Segment> segments;
};

/// Parses the tokens of `text`; throws SyntaxError (column and what was
/// expected, unknown sites with a suggestion, empty tasks, nesting too deep,
/// temporal operators the language does not have, with what to write instead).
///
/// Spellings from temporal logic (spec): `a -> b` (`=>`, `implies`) is built
/// as `!a | b` and `a <-> b` (`<=>`, `iff`) as `(a & b) | (!a & !b)`, both
/// looser than `|`, `<->` looser than `->`; `->` is right associative and
/// `<->` does not chain. `G`, `[]` and `always` give Always nodes (resolved by
/// extractAvoidClauses). `G`, `X` and `always` are operators only directly
/// before an operand, `U`, `R`, `W`, `M`, `implies` and `iff` only between two
/// operands; elsewhere they are site names.
Ast parse(const std::string& text, const std::vector<Token>& tokens, const SiteTable& sites);

}  // namespace missionplan::language
