// compileMission: tokens -> syntax tree (shunting-yard, Parser.cpp) -> tasks.
// This file reads the nested form, emits each task's postfix program and
// collects the mixed-precedence warnings. Every walk is iterative, so deep
// input cannot exhaust the call stack.

#include "mission/Compiler.h"

#include <algorithm>
#include <string_view>
#include <utility>

#include "common/Error.h"
#include "common/Limits.h"
#include "mission/Lexer.h"
#include "mission/Parser.h"
#include "mission/SiteTable.h"

namespace missionplan {

namespace {

using language::Ast;
using language::Node;
using language::NodeKind;
using language::Token;

using limits::kMaxMissionBytes;
using limits::kMaxTasks;
constexpr std::size_t kMaxWarnings = 20;

std::string trim(std::string_view s) {
    const auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; };
    while (!s.empty() && ws(s.front())) s.remove_prefix(1);
    while (!s.empty() && ws(s.back())) s.remove_suffix(1);
    return std::string(s);
}

std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r' || c == '\t' || c == '\f' || c == '\v') c = ' ';
    return s;
}

std::size_t codePoints(std::string_view s) {
    return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    }));
}

class TaskBuilder {
public:
    TaskBuilder(const std::string& text, const std::vector<Token>& toks, Ast& ast, std::size_t numSites)
        : text_(text), toks_(toks), ast_(ast), local_(numSites, -1) {}

    // Appends the task(s) of one `;`-separated segment: one, or several when
    // the segment is in the nested form.
    void segment(const language::Segment& seg, std::vector<Task>& out) {
        int group = seg.root;
        bool whole = true;  // the task is the segment as written (its text is the segment)
        for (;;) {
            // `<>(phi)` around a whole task group is just that group.
            while (node(group).kind == NodeKind::Next) group = node(group).children[0], whole = false;
            const Found f = findNext(group);
            int root = group;
            std::size_t holeBegin = 0, holeEnd = 0;
            if (f.next >= 0) {
                Node& parent = node(f.parent);
                const std::size_t pos = f.pos;
                const Node& nx = node(f.next);
                // Cut the nested task and the '&' that joins it from this task.
                const std::size_t opIdx = pos > 0 ? pos - 1 : 0;
                const Token& op = toks_[static_cast<std::size_t>(parent.ops[opIdx])];
                holeBegin = pos > 0 ? op.begin : nx.begin;
                holeEnd = pos > 0 ? nx.end : op.end;
                parent.children.erase(parent.children.begin() + static_cast<std::ptrdiff_t>(pos));
                parent.ops.erase(parent.ops.begin() + static_cast<std::ptrdiff_t>(opIdx));
                if (f.parent == group && parent.children.size() == 1) {
                    root = parent.children[0];
                    whole = false;
                    holeBegin = holeEnd = 0;
                }
            }
            const Node& r = node(root);
            std::size_t b = whole ? r.begin : r.innerBegin, e = whole ? r.end : r.innerEnd;
            std::string src;
            if (holeEnd > holeBegin && holeBegin >= b && holeEnd <= e) {
                const std::string left = trim(std::string_view(text_).substr(b, holeBegin - b));
                const std::string right = trim(std::string_view(text_).substr(holeEnd, e - holeEnd));
                src = left.empty() || right.empty() ? left + right : left + " " + right;
            } else
                src = text_.substr(b, e - b);
            out.push_back(emit(root, trim(src)));
            if (f.next < 0) return;
            group = node(f.next).children[0];
            whole = false;
        }
    }

private:
    struct Found {
        int next = -1, parent = -1;
        std::size_t pos = 0;
    };

    Node& node(int n) { return ast_.nodes[static_cast<std::size_t>(n)]; }
    int column(int token) const { return toks_[static_cast<std::size_t>(token)].column; }

    // The `<>(...)` that opens the next task: a conjunct of the group (through
    // any chain of '&', parenthesised or not). Any other `<>(...)` is an error.
    Found findNext(int group) {
        struct Item {
            int n, parent;
            std::size_t pos;
            int under;  // innermost ancestor that is not an '&', or -1
        };
        Found found;
        std::vector<Item> stack{{group, -1, 0, -1}};
        while (!stack.empty()) {
            const Item it = stack.back();
            stack.pop_back();
            const Node& nd = node(it.n);
            if (nd.kind == NodeKind::Next) {
                if (it.under >= 0) misplacedNext(it.n, it.under);
                if (found.next >= 0)
                    throw SyntaxError(column(nd.token), "a task can be followed by only one nested task, but the "
                                                        "one at column " + std::to_string(column(node(found.next).token)) +
                                                        " already opens the next one" + atomHint(it.n));
                found = {it.n, it.parent, it.pos};
                continue;  // its inside belongs to the next task
            }
            const int under = nd.kind == NodeKind::And ? it.under : it.n;
            for (std::size_t k = nd.children.size(); k-- > 0;) stack.push_back({nd.children[k], it.n, k, under});
        }
        return found;
    }

    std::string atomHint(int next) {
        const Node& inner = node(node(next).children[0]);
        if (inner.kind != NodeKind::Atom) return "";
        const std::string name(language::tokenText(text_, toks_[static_cast<std::size_t>(inner.token)]));
        return " (for the atom, write <>" + name + " without parentheses)";
    }

    // How the user wrote the opening of a nested task: '<>(', 'F(' or '◇('.
    std::string marker(int next) {
        return "'" + std::string(language::tokenText(text_, toks_[static_cast<std::size_t>(node(next).token)])) + "('";
    }

    [[noreturn]] void misplacedNext(int next, int under) {
        const Node& u = node(under);
        std::string where;
        switch (u.kind) {
            case NodeKind::Or: where = "under '|'"; break;
            case NodeKind::Not: where = "under '!'"; break;
            default: where = "inside atleast(...)"; break;
        }
        throw SyntaxError(column(node(next).token),
                          marker(next) + " opens the next task (the nested form), so it cannot appear " + where + " (column " +
                              std::to_string(column(u.token)) + "); it must be a conjunct of its task, as in "
                              "(phi_1) & <>(phi_2)" + atomHint(next));
    }

    // Postfix program of the tree at `root` (Next nodes already cut out).
    Task emit(int root, std::string src) {
        std::vector<Instr> program;
        std::vector<int> atoms;
        struct Frame {
            int n;
            std::size_t done;
        };
        std::vector<Frame> stack{{root, 0}};
        while (!stack.empty()) {
            Frame& f = stack.back();
            const Node& nd = node(f.n);
            if (nd.kind != NodeKind::Atom && f.done < nd.children.size()) {
                const int child = nd.children[f.done];
                stack.push_back({child, 0});
                continue;
            }
            switch (nd.kind) {
                case NodeKind::Atom: {
                    int& l = local_[static_cast<std::size_t>(nd.site)];
                    if (l < 0) l = static_cast<int>(atoms.size()), atoms.push_back(nd.site);
                    program.push_back({Op::Atom, l});
                    break;
                }
                case NodeKind::Not: program.push_back({Op::Not}); break;
                case NodeKind::AtLeast:
                    program.push_back({Op::AtLeast, nd.k, static_cast<int>(nd.children.size())});
                    break;
                case NodeKind::And:
                case NodeKind::Or: break;  // emitted between the operands, below
                case NodeKind::Next: throw SyntaxError(1, "internal error: nested task left in a task");
            }
            stack.pop_back();
            if (!stack.empty()) {
                Frame& p = stack.back();
                ++p.done;
                const NodeKind pk = node(p.n).kind;
                if ((pk == NodeKind::And || pk == NodeKind::Or) && p.done >= 2)
                    program.push_back({pk == NodeKind::And ? Op::And : Op::Or});
            }
        }
        for (int s : atoms) local_[static_cast<std::size_t>(s)] = -1;
        return Task(std::move(program), std::move(atoms), std::move(src));
    }

    const std::string& text_;
    const std::vector<Token>& toks_;
    Ast& ast_;
    std::vector<int> local_;  // site -> local atom index in the task being emitted
};

// One warning per '|' chain that has an unparenthesised '&' operand.
std::vector<std::string> mixedPrecedenceWarnings(const std::string& text, const std::vector<Token>& toks,
                                                 const Ast& ast) {
    std::vector<std::pair<int, std::string>> found;
    for (const Node& nd : ast.nodes) {
        if (nd.kind != NodeKind::Or) continue;
        int column = 0;
        // Spell out the reading only for short formulas: nested '|' levels
        // would otherwise copy the text once per level.
        const bool spell = nd.innerEnd - nd.innerBegin <= 640;
        std::string reading;
        std::string_view firstAnd;
        std::size_t pos = nd.innerBegin;
        for (int c : nd.children) {
            const Node& ch = ast.nodes[static_cast<std::size_t>(c)];
            if (ch.kind != NodeKind::And || ch.parens != 0) continue;
            if (column == 0) {
                column = toks[static_cast<std::size_t>(ch.ops[0])].column;
                firstAnd = std::string_view(text).substr(ch.begin, ch.end - ch.begin);
            }
            if (!spell) break;
            reading += text.substr(pos, ch.begin - pos) + "(" + text.substr(ch.begin, ch.end - ch.begin) + ")";
            pos = ch.end;
        }
        if (column == 0) continue;
        std::string msg = "column " + std::to_string(column) + ": '&' and '|' are mixed without parentheses; '&' binds "
                          "tighter than '|', so ";
        if (!reading.empty() && codePoints(reading) + codePoints(std::string_view(text).substr(pos, nd.innerEnd - pos)) <= 160)
            msg += "this reads as " + oneLine(reading + text.substr(pos, nd.innerEnd - pos));
        else
            msg += oneLine(language::quoted(firstAnd)) + " is read as one operand of '|'";
        msg += "; add parentheses to say what you mean";
        found.emplace_back(column, std::move(msg));
    }
    std::sort(found.begin(), found.end());
    std::vector<std::string> out;
    for (auto& w : found) {
        if (out.size() == kMaxWarnings) {
            out.push_back("and " + std::to_string(found.size() - kMaxWarnings) +
                          " more places where '&' and '|' are mixed without parentheses");
            break;
        }
        out.push_back(std::move(w.second));
    }
    return out;
}

}  // namespace

Mission compileMission(const std::string& text, const std::vector<std::string>& siteNames, const std::vector<int>& avoid) {
    if (text.size() > kMaxMissionBytes)
        throw InputError("mission", "the mission text is too long (" + std::to_string(text.size()) +
                                        " bytes; the limit is " + std::to_string(kMaxMissionBytes) + ")");
    for (int a : avoid)
        if (a < 0 || static_cast<std::size_t>(a) >= siteNames.size())
            throw InputError("avoid", "site index " + std::to_string(a) + " is out of range (there are " +
                                          std::to_string(siteNames.size()) + " sites)");
    const language::SiteTable sites(siteNames);
    const std::vector<Token> toks = language::tokenize(text);
    Ast ast = language::parse(text, toks, sites);
    std::vector<std::string> warnings = mixedPrecedenceWarnings(text, toks, ast);
    TaskBuilder builder(text, toks, ast, siteNames.size());
    std::vector<Task> tasks;
    for (const language::Segment& seg : ast.segments) {
        builder.segment(seg, tasks);
        if (tasks.size() > kMaxTasks)
            throw SyntaxError(toks[static_cast<std::size_t>(seg.firstToken)].column,
                              "a mission may have at most " + std::to_string(kMaxTasks) + " tasks");
    }
    return Mission(std::move(tasks), avoid, siteNames, std::move(warnings));
}

}  // namespace missionplan
