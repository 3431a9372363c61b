#include "mission/Parser.h"

#include <string>
#include <string_view>

#include "common/Error.h"

namespace missionplan::language {

namespace {

// Entries of the operator stack. LParen and AtLeast are the open groups.
enum class FrameKind : std::uint8_t { LParen, AtLeast, Not, Next, Always, And, Or, Implies, Iff };

struct Frame {
    FrameKind kind;
    int token;
    int k = 0;
    int kToken = -1;
    std::size_t operandBase = 0;
};

int precedence(FrameKind k) {
    switch (k) {
        case FrameKind::Not:
        case FrameKind::Next:
        case FrameKind::Always:
            return 5;
        case FrameKind::And:
            return 4;
        case FrameKind::Or:
            return 3;
        case FrameKind::Implies:
            return 2;
        case FrameKind::Iff:
            return 1;
        default:
            return 0;  // groups: never popped by an operator
    }
}

std::uint64_t saturatingAdd(std::uint64_t a, std::uint64_t b) { return a > ~b ? ~std::uint64_t{0} : a + b; }

// What the temporal operators the language lacks are called.
const char* temporalName(std::string_view w) {
    if (w == "U") return "until";
    if (w == "R") return "release";
    if (w == "W") return "weak until";
    if (w == "M") return "strong release";
    if (w == "X") return "next";
    if (w == "G" || w == "always") return "always";
    return nullptr;
}

}  // namespace

const char* const kTemporalInstead =
    "write the tasks in order with ';' (for example 'A ; B'), keep a site out of a task with '!' (for example "
    "'B & !A' reaches B without visiting A on the way), or out of the whole mission with avoid (or 'G !A')";

namespace {

const char* const kInstead = kTemporalInstead;

class ShuntingYard {
public:
    ShuntingYard(const std::string& text, const std::vector<Token>& tokens, const SiteTable& sites)
        : text_(text), toks_(tokens), sites_(sites) {}

    Ast run() {
        bool expectOperand = true;
        int segStart = 0, prevSep = -1;
        for (int i = 0;; ++i) {
            const Token& t = toks_[static_cast<std::size_t>(i)];
            if (expectOperand) {
                switch (t.kind) {
                    case Tok::Word: {
                        const std::string_view w = tokenText(text_, t);
                        if (w == "not") {
                            ops_.push_back({FrameKind::Not, i});
                        } else if ((w == "G" || w == "always") && startsOperand(i + 1)) {
                            ops_.push_back({FrameKind::Always, i});
                        } else if (w == "X" && startsOperand(i + 1)) {
                            throw SyntaxError(t.column,
                                              "'X' (next) is not part of the mission language: a plan is an "
                                              "order of visits, not of time steps; " +
                                                  std::string(kInstead));
                        } else if (w == "and" || w == "or" || w == "then") {
                            if (w == "then" && i == segStart) emptyTask(i, prevSep);
                            expectedOperand(i, segStart);
                        } else if (w == "atleast" && tok(i + 1).kind == Tok::LParen) {
                            i = openAtLeast(i);
                        } else if (w == "F" && (tok(i + 1).kind == Tok::LParen ||
                                                (tok(i + 1).kind == Tok::Word && !isOperatorWord(i + 1)))) {
                            expectOperand = !eventually(i);
                        } else {
                            pushAtom(i, i);
                            expectOperand = false;
                        }
                        break;
                    }
                    case Tok::Diamond:
                        expectOperand = !eventually(i);
                        break;
                    case Tok::Not:
                        ops_.push_back({FrameKind::Not, i});
                        break;
                    case Tok::Box:
                        if (!startsOperand(i + 1))
                            throw SyntaxError(tok(i + 1).column,
                                              "expected a negated site after '[]' (always), as in "
                                              "'[] !WET' (avoid WET for the whole mission), found " +
                                                  describeToken(text_, tok(i + 1)));
                        ops_.push_back({FrameKind::Always, i});
                        break;
                    case Tok::LParen:
                        openGroup(i), ops_.push_back({FrameKind::LParen, i});
                        break;
                    default:
                        if ((t.kind == Tok::Semi || t.kind == Tok::End) && i == segStart) emptyTask(i, prevSep);
                        expectedOperand(i, segStart);
                }
                continue;
            }
            std::string_view w = t.kind == Tok::Word ? tokenText(text_, t) : std::string_view();
            if (t.kind == Tok::And || w == "and") {
                binary(FrameKind::And, i);
                expectOperand = true;
            } else if (t.kind == Tok::Or || w == "or") {
                binary(FrameKind::Or, i);
                expectOperand = true;
            } else if (t.kind == Tok::Implies || w == "implies") {
                binary(FrameKind::Implies, i);
                expectOperand = true;
            } else if (t.kind == Tok::Iff || w == "iff") {
                binary(FrameKind::Iff, i);
                expectOperand = true;
            } else if (w == "U" || w == "R" || w == "W" || w == "M") {
                temporalBinary(i);
            } else if (t.kind == Tok::RParen) {
                closeGroup(i);
            } else if (t.kind == Tok::Comma) {
                comma(i);
                expectOperand = true;
            } else if (t.kind == Tok::Semi || t.kind == Tok::End || w == "then") {
                endSegment(i, segStart);
                if (t.kind == Tok::End) return std::move(ast_);
                segStart = i + 1, prevSep = i;
                expectOperand = true;
            } else {
                expectedOperator(i);
            }
        }
    }

private:
    const Token& tok(int i) const { return toks_[static_cast<std::size_t>(i)]; }
    Node& node(int n) { return ast_.nodes[static_cast<std::size_t>(n)]; }
    bool isOperatorWord(int i) const {
        const std::string_view w = tokenText(text_, tok(i));
        return w == "and" || w == "or" || w == "then";
    }
    // Whether token i can begin an operand (so a G, X or always before it is an operator).
    bool startsOperand(int i) const {
        const Token& t = tok(i);
        switch (t.kind) {
            case Tok::Word: {
                const std::string_view w = tokenText(text_, t);
                return !isOperatorWord(i) && w != "implies" && w != "iff";
            }
            case Tok::Not:
            case Tok::LParen:
            case Tok::Diamond:
            case Tok::Box:
                return true;
            default:
                return false;
        }
    }
    int popOperand() {
        if (operands_.empty()) throw SyntaxError(1, "internal error: operand stack underflow");
        const int n = operands_.back();
        operands_.pop_back();
        return n;
    }
    int addNode(Node n) {
        ast_.nodes.push_back(std::move(n));
        return static_cast<int>(ast_.nodes.size()) - 1;
    }

    // `<>`, `◇` or `F` at token i: an atom when a site name follows (returns
    // true, i at the name), `Next` when '(' follows (returns false).
    bool eventually(int& i) {
        const Token& next = tok(i + 1);
        if (next.kind == Tok::Word) {
            pushAtom(i, i + 1);
            ++i;
            return true;
        }
        if (next.kind == Tok::LParen) {
            ops_.push_back({FrameKind::Next, i});
            return false;
        }
        std::string reason = "expected a site name or '(' after " + describeToken(text_, tok(i)) + ", found " +
                             describeToken(text_, next);
        if (next.kind == Tok::Not)
            reason +=
                ": 'eventually not' is not part of the mission language; to keep a site out of a task write "
                "'!A' in it, to keep it out of the whole mission use avoid (or 'G !A')";
        else if (next.kind == Tok::Box || (next.kind == Tok::Word && tokenText(text_, next) == "G"))
            reason +=
                ": 'eventually always' is not part of the mission language (a plan is a finite order of "
                "visits); " +
                std::string(kInstead);
        throw SyntaxError(next.column, reason);
    }

    // `a U b` and the other binary temporal operators: an error naming the
    // operator and what to write instead (for `!a U b`, the task `b & !a`).
    [[noreturn]] void temporalBinary(int i) {
        const std::string_view w = tokenText(text_, tok(i));
        std::string reason = "'" + std::string(w) + "' (" + temporalName(w) + ") is not part of the mission language; ";
        const Token& next = tok(i + 1);
        const bool negatedSiteBefore = i >= 2 && tok(i - 1).kind == Tok::Word && tok(i - 2).kind == Tok::Not;
        if (w == "U" && negatedSiteBefore && next.kind == Tok::Word && !isOperatorWord(i + 1)) {
            const std::string a(tokenText(text_, tok(i - 1))), b(tokenText(text_, next));
            reason += "to reach " + b + " without visiting " + a + " on the way, write the task '" + b + " & !" + a +
                      "'; to do things in order, separate the tasks with ';'";
        } else {
            reason += kInstead;
        }
        throw SyntaxError(tok(i).column, reason);
    }

    void pushAtom(int marker, int name) {
        const std::string_view s = tokenText(text_, tok(name));
        const int site = sites_.find(s);
        if (site < 0) {
            std::string reason = "unknown site " + quoted(s);
            if (const char* op = temporalName(s)) {
                reason += ": '" + std::string(s) + "' (" + op + ") is not part of the mission language here";
                reason += std::string(s) == "G" || s == "always"
                              ? "; 'G' is accepted only before negated sites, as in 'G !WET' (avoid WET for the "
                                "whole mission)"
                              : "; " + std::string(kInstead);
            } else {
                const std::string guess = sites_.suggest(s);
                if (!guess.empty()) reason += "; did you mean " + quoted(guess) + "?";
            }
            throw SyntaxError(tok(name).column, reason);
        }
        Node n{NodeKind::Atom};
        n.site = site;
        n.token = name;
        n.begin = n.innerBegin = tok(marker).begin;
        n.end = n.innerEnd = tok(name).end;
        operands_.push_back(addNode(std::move(n)));
    }

    void openGroup(int i) {
        if (++depth_ > kMaxNesting)
            throw SyntaxError(tok(i).column, "parentheses and atleast(...) nested deeper than " +
                                                 std::to_string(kMaxNesting) + " levels");
    }

    // `atleast` at i, '(' at i + 1: reads "k ," and returns the comma's index.
    int openAtLeast(int i) {
        openGroup(i);
        const Token& kt = tok(i + 2);
        if (kt.kind != Tok::Number)
            throw SyntaxError(
                kt.column, "expected the count k (a whole number) after 'atleast(', found " + describeToken(text_, kt));
        const std::string_view digits = tokenText(text_, kt);
        int k = 0;
        for (char c : digits) k = k > 100000000 ? 1000000000 : k * 10 + (c - '0');  // saturates: far above any m
        const Token& ct = tok(i + 3);
        if (ct.kind == Tok::RParen)
            throw SyntaxError(ct.column, "atleast(k, e1, ..., em) needs at least one operand after the count");
        if (ct.kind != Tok::Comma)
            throw SyntaxError(ct.column,
                              "expected ',' after the count in 'atleast(', found " + describeToken(text_, ct));
        Frame f{FrameKind::AtLeast, i};
        f.k = k;
        f.kToken = i + 2;
        f.operandBase = operands_.size();
        ops_.push_back(f);
        return i + 3;
    }

    void apply(const Frame& f) {
        if (f.kind == FrameKind::Not || f.kind == FrameKind::Next || f.kind == FrameKind::Always) {
            const int c = popOperand();
            Node n{f.kind == FrameKind::Not    ? NodeKind::Not
                   : f.kind == FrameKind::Next ? NodeKind::Next
                                               : NodeKind::Always};
            n.token = f.token;
            n.children = {c};
            n.begin = n.innerBegin = tok(f.token).begin;
            n.end = n.innerEnd = node(c).end;
            n.size = saturatingAdd(node(c).size, f.kind == FrameKind::Not ? 1 : 0);
            operands_.push_back(addNode(std::move(n)));
            return;
        }
        const int r = popOperand(), l = popOperand();
        if (f.kind == FrameKind::Implies || f.kind == FrameKind::Iff) {
            operands_.push_back(f.kind == FrameKind::Implies ? implication(f.token, l, r) : equivalence(f.token, l, r));
            return;
        }
        const NodeKind kind = f.kind == FrameKind::And ? NodeKind::And : NodeKind::Or;
        const std::size_t rEnd = node(r).end;
        if (node(l).kind == kind && node(l).parens == 0 && !node(l).derived) {  // extend the chain a & b & ...
            Node& ln = node(l);
            ln.children.push_back(r);
            ln.ops.push_back(f.token);
            ln.end = ln.innerEnd = rEnd;
            ln.size = saturatingAdd(ln.size, saturatingAdd(node(r).size, 1));
            operands_.push_back(l);
            return;
        }
        operands_.push_back(junction(kind, f.token, l, r, false));
    }

    int junction(NodeKind kind, int token, int l, int r, bool derived) {
        Node n{kind};
        n.token = token;
        n.children = {l, r};
        n.ops = {token};
        n.begin = n.innerBegin = node(l).begin;
        n.end = n.innerEnd = node(r).end;
        n.derived = derived;
        n.size = saturatingAdd(saturatingAdd(node(l).size, node(r).size), 1);
        return addNode(std::move(n));
    }

    int negation(int token, int c) {
        Node n{NodeKind::Not};
        n.token = token;
        n.children = {c};
        n.begin = n.innerBegin = node(c).begin;
        n.end = n.innerEnd = node(c).end;
        n.derived = true;
        n.size = saturatingAdd(node(c).size, 1);
        return addNode(std::move(n));
    }

    // `a -> b` is `!a | b`.
    int implication(int token, int l, int r) { return junction(NodeKind::Or, token, negation(token, l), r, true); }

    // `a <-> b` is `(a & b) | (!a & !b)`. The operands are shared, not copied,
    // in the tree; the program repeats them, so the size is bounded here.
    int equivalence(int token, int l, int r) {
        const int both = junction(NodeKind::And, token, l, r, true);
        const int neither = junction(NodeKind::And, token, negation(token, l), negation(token, r), true);
        const int n = junction(NodeKind::Or, token, both, neither, true);
        if (node(n).size > kMaxExpandedSize)
            throw SyntaxError(tok(token).column,
                              "the task is too large once '<->' is expanded (each '<->' repeats "
                              "both sides; the limit is " +
                                  std::to_string(kMaxExpandedSize) +
                                  " operations): split it or write it without nesting '<->'");
        return n;
    }

    // Applies the operators on top of the stack binding at least as tightly
    // as `minPrecedence` (left associative), stopping at an open group.
    void reduce(int minPrecedence) {
        while (!ops_.empty()) {
            const int p = precedence(ops_.back().kind);
            if (p == 0 || p < minPrecedence) break;
            const Frame f = ops_.back();
            ops_.pop_back();
            apply(f);
        }
    }

    // '&' and '|' are left associative, '->' right associative, '<->' does not chain.
    void binary(FrameKind kind, int i) {
        const bool left = kind == FrameKind::And || kind == FrameKind::Or;
        reduce(precedence(kind) + (left ? 0 : 1));
        if (kind == FrameKind::Iff && !ops_.empty() && ops_.back().kind == FrameKind::Iff)
            throw SyntaxError(tok(i).column,
                              "'<->' does not chain: add parentheses to say which is meant, as in "
                              "'(a <-> b) <-> c' (the first one is at column " +
                                  std::to_string(tok(ops_.back().token).column) + ")");
        ops_.push_back({kind, i});
    }

    const Frame* innermostGroup() const {
        for (auto it = ops_.rbegin(); it != ops_.rend(); ++it)
            if (precedence(it->kind) == 0) return &*it;
        return nullptr;
    }

    void closeGroup(int i) {
        reduce(1);
        if (ops_.empty()) throw SyntaxError(tok(i).column, "unbalanced ')': no '(' is open here");
        const Frame f = ops_.back();
        ops_.pop_back();
        --depth_;
        if (f.kind == FrameKind::LParen) {
            Node& n = node(operands_.back());
            ++n.parens;
            n.begin = tok(f.token).begin;
            n.end = tok(i).end;
            return;
        }
        const std::size_t m = operands_.size() - f.operandBase;
        if (f.k < 1 || static_cast<std::size_t>(f.k) > m)
            throw SyntaxError(tok(f.kToken).column, "atleast(k, e1, ..., em) needs 1 <= k <= m, but k is " +
                                                        std::string(tokenText(text_, tok(f.kToken))) + " and m is " +
                                                        std::to_string(m));
        Node n{NodeKind::AtLeast};
        n.k = f.k;
        n.token = f.token;
        n.children.assign(operands_.begin() + static_cast<std::ptrdiff_t>(f.operandBase), operands_.end());
        for (int c : n.children) n.size = saturatingAdd(n.size, node(c).size);
        operands_.resize(f.operandBase);
        n.begin = n.innerBegin = tok(f.token).begin;
        n.end = n.innerEnd = tok(i).end;
        operands_.push_back(addNode(std::move(n)));
    }

    void comma(int i) {
        reduce(1);
        if (ops_.empty() || ops_.back().kind != FrameKind::AtLeast) {
            std::string reason = "unexpected ',': commas only separate the operands of atleast(...)";
            if (!ops_.empty())
                reason += "; expected ')' for '(' at column " + std::to_string(tok(ops_.back().token).column);
            throw SyntaxError(tok(i).column, reason);
        }
    }

    void endSegment(int i, int segStart) {
        reduce(1);
        if (!ops_.empty()) {
            // At the '(' itself: in a scenario the task may go on for lines after it.
            const Frame& f = ops_.back();
            const Token& t = tok(i);
            const std::string where = t.kind == Tok::End
                                          ? "the end of the text"
                                          : describeToken(text_, t) + " at column " + std::to_string(t.column);
            throw SyntaxError(tok(f.token).column,
                              "this " + std::string(f.kind == FrameKind::AtLeast ? "'atleast('" : "'('") +
                                  " is never closed: missing ')' before " + where);
        }
        if (operands_.size() != 1) throw SyntaxError(tok(i).column, "internal error: malformed task");
        ast_.segments.push_back({operands_.back(), segStart, i});
        operands_.clear();
    }

    [[noreturn]] void emptyTask(int i, int prevSep) {
        const Token& t = tok(i);
        if (prevSep < 0) {
            if (t.kind == Tok::End) throw SyntaxError(1, "the mission is empty: expected at least one task");
            throw SyntaxError(t.column, "empty task before " + describeToken(text_, t));
        }
        const std::string sep =
            describeToken(text_, tok(prevSep)) + " at column " + std::to_string(tok(prevSep).column);
        if (t.kind == Tok::End) throw SyntaxError(t.column, "empty task after " + sep + " (nothing follows it)");
        throw SyntaxError(t.column, "empty task between " + sep + " and " + describeToken(text_, t));
    }

    [[noreturn]] void expectedOperand(int i, int segStart) {
        const Token& t = tok(i);
        std::string where = i == segStart ? (segStart == 0 ? "at the start of the mission" : "at the start of the task")
                                          : "after " + describeToken(text_, tok(i - 1));
        std::string reason = "expected a site name, '(' or '!' " + where + ", found " + describeToken(text_, t);
        if (t.kind == Tok::Word && isOperatorWord(i))
            reason += " (a keyword; a site with this name is written <>" + std::string(tokenText(text_, t)) + ")";
        throw SyntaxError(t.column, reason);
    }

    [[noreturn]] void expectedOperator(int i) {
        const Frame* g = innermostGroup();
        std::string what = "'&', '|'";
        if (g == nullptr)
            what += ", ';' or the end of the text";
        else if (g->kind == FrameKind::AtLeast)
            what += ", ',' or ')'";
        else
            what += " or ')'";
        std::string reason = "expected " + what + " after " + describeToken(text_, tok(i - 1)) + ", found " +
                             describeToken(text_, tok(i));
        const std::string_view w = tokenText(text_, tok(i));
        if (tok(i).kind == Tok::Box || w == "G" || w == "always")
            reason +=
                " ('G !A', avoid A for the whole mission, stands as a task of its own, 'G !A ; ...', or is "
                "joined to the first task with '&')";
        else if (w == "X")
            reason += " ('X' (next) is not part of the mission language; " + std::string(kInstead) + ")";
        throw SyntaxError(tok(i).column, reason);
    }

    const std::string& text_;
    const std::vector<Token>& toks_;
    const SiteTable& sites_;
    Ast ast_;
    std::vector<Frame> ops_;
    std::vector<int> operands_;
    int depth_ = 0;
};

}  // namespace

Ast parse(const std::string& text, const std::vector<Token>& tokens, const SiteTable& sites) {
    if (tokens.empty() || tokens.back().kind != Tok::End) throw SyntaxError(1, "internal error: no end token");
    return ShuntingYard(text, tokens, sites).run();
}

}  // namespace missionplan::language
