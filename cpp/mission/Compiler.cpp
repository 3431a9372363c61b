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
    return static_cast<std::size_t>(
        std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

class TaskBuilder {
public:
    TaskBuilder(const std::string& text, const std::vector<Token>& toks, Ast& ast, std::size_t numSites)
        : text_(text), toks_(toks), ast_(ast), local_(numSites, -1), parent_(ast.nodes.size(), -1) {}

    /// Sites avoided by `G !a` clauses (spec: Spellings from temporal logic), in order.
    const std::vector<int>& avoided() const noexcept { return avoided_; }
    /// Warnings about `->` and `<->` tasks that are done at once.
    const std::vector<std::string>& notes() const noexcept { return notes_; }

    // Appends the task(s) of one `;`-separated segment: one, several when the
    // segment is in the nested form, none when it only avoids (`G !WET`).
    void segment(const language::Segment& seg, std::vector<Task>& out) {
        int group = seg.root;
        bool whole = true;                           // the task is the segment as written (its text is the segment)
        if (node(group).kind == NodeKind::Always) {  // `G !WET` as an item of its own
            takeAvoid(group);
            return;
        }
        for (;;) {
            // `<>(phi)` around a whole task group is just that group.
            while (node(group).kind == NodeKind::Next) group = node(group).children[0], whole = false;
            const Found f = find(group);
            int root = group;
            holes_.clear();
            if (!f.always.empty()) {
                if (node(group).kind == NodeKind::Always) {
                    takeAvoid(group);
                    root = -1;
                } else {
                    for (const Hit& h : f.always) {
                        if (h.under >= 0) misplacedAlways(h.n, h.under);
                        takeAvoid(h.n);
                        cut(h.n, group);
                    }
                }
            }
            if (f.next >= 0) cut(f.next, group);
            if (root >= 0 && node(root).kind == NodeKind::And && node(root).children.size() <= 1) {
                root = node(root).children.empty() ? -1 : node(root).children[0];
                whole = false;
            }
            if (root >= 0) {
                // `G !a` in a later task would mean "from here on" in LTL.
                if (!out.empty() && !f.always.empty()) laterAlways(f.always.front().n, out.size() + 1);
                out.push_back(emit(root, taskText(root, whole), whole ? node(root).begin : node(root).innerBegin));
                if (out.back().trueOnEmpty()) derivedTrueOnEmpty(root);
            }
            if (f.next < 0) return;
            group = node(f.next).children[0];
            whole = false;
        }
    }

private:
    struct Hit {
        int n, parent;
        int under;  // innermost ancestor that is not an '&' (as written), or -1
    };
    struct Found {
        int next = -1;
        int nextUnder = -1;
        std::vector<Hit> always;
    };

    Node& node(int n) { return ast_.nodes[static_cast<std::size_t>(n)]; }
    const Token& tok(int t) const { return toks_[static_cast<std::size_t>(t)]; }
    int column(int token) const { return tok(token).column; }
    std::string spelled(int token) const { return std::string(language::tokenText(text_, tok(token))); }

    // The `<>(...)` that opens the next task, a conjunct of the group (through
    // any chain of '&', parenthesised or not), and the `G ...` clauses. Any
    // other `<>(...)` is an error; misplaced `G` clauses are left to the caller.
    Found find(int group) {
        struct Item {
            int n, parent, under;
        };
        Found found;
        std::vector<Item> stack{{group, -1, -1}};
        while (!stack.empty()) {
            const Item it = stack.back();
            stack.pop_back();
            parent_[static_cast<std::size_t>(it.n)] = it.parent;
            const Node& nd = node(it.n);
            if (nd.kind == NodeKind::Next) {
                if (it.under >= 0) misplacedNext(it.n, it.under);
                if (found.next >= 0)
                    throw SyntaxError(column(nd.token),
                                      "a task can be followed by only one nested task, but the "
                                      "one at column " +
                                          std::to_string(column(node(found.next).token)) +
                                          " already opens the next one" + atomHint(it.n));
                found.next = it.n;
                continue;  // its inside belongs to the next task
            }
            if (nd.kind == NodeKind::Always) {
                found.always.push_back({it.n, it.parent, it.under});
                continue;
            }
            const int under = nd.kind == NodeKind::And && !nd.derived ? it.under : it.n;
            for (std::size_t k = nd.children.size(); k-- > 0;) stack.push_back({nd.children[k], it.n, under});
        }
        return found;
    }

    // Removes conjunct `n` (and the '&' that joins it) from its chain; a chain
    // left empty is removed from its own chain in turn, up to `group`.
    void cut(int n, int group) {
        while (n != group) {
            const int p = parent_[static_cast<std::size_t>(n)];
            Node& parent = node(p);
            const auto it = std::find(parent.children.begin(), parent.children.end(), n);
            const std::size_t pos = static_cast<std::size_t>(it - parent.children.begin());
            const Node& c = node(n);
            if (pos > 0) {
                holes_.emplace_back(tok(parent.ops[pos - 1]).begin, c.end);
                parent.ops.erase(parent.ops.begin() + static_cast<std::ptrdiff_t>(pos - 1));
            } else if (!parent.ops.empty()) {
                holes_.emplace_back(c.begin, tok(parent.ops[0]).end);
                parent.ops.erase(parent.ops.begin());
            } else {
                holes_.emplace_back(c.begin, c.end);
            }
            parent.children.erase(it);
            if (!parent.children.empty()) return;
            n = p;
        }
    }

    // The task's source text: the root as written (with its parentheses when
    // `whole`), without the parts cut out of it.
    std::string taskText(int root, bool whole) {
        const Node& r = node(root);
        const std::size_t b = whole ? r.begin : r.innerBegin, e = whole ? r.end : r.innerEnd;
        std::sort(holes_.begin(), holes_.end());
        std::string src;
        std::size_t pos = b;
        auto piece = [&](std::size_t to) {
            if (to <= pos) return;
            const std::string t = trim(std::string_view(text_).substr(pos, to - pos));
            if (!t.empty()) src += (src.empty() ? "" : " ") + t;
        };
        for (const auto& [hb, he] : holes_) {
            if (he <= b || hb >= e) continue;
            piece(std::max(hb, b));
            pos = std::max(pos, std::min(he, e));
        }
        piece(e);
        return src;
    }

    // `G !a`, `G (!a & !b)`: adds the sites to the avoid list, or says why not.
    void takeAvoid(int always) {
        std::vector<int> stack{node(always).children[0]};
        while (!stack.empty()) {
            const int n = stack.back();
            stack.pop_back();
            const Node& nd = node(n);
            if (nd.kind == NodeKind::And && !nd.derived) {
                for (std::size_t k = nd.children.size(); k-- > 0;) stack.push_back(nd.children[k]);
            } else if (nd.kind == NodeKind::Not && !nd.derived && node(nd.children[0]).kind == NodeKind::Atom) {
                const int site = node(nd.children[0]).site;
                if (std::find(avoided_.begin(), avoided_.end(), site) == avoided_.end()) avoided_.push_back(site);
            } else {
                const Node& a = node(always);
                const std::string op = spelled(a.token);
                throw SyntaxError(column(a.token),
                                  "'" + op + "' (always) is accepted only before negated sites: '" + op +
                                      " !WET' avoids WET for the whole mission; '" + op + "' applied to " +
                                      language::quoted(std::string_view(text_).substr(nd.begin, nd.end - nd.begin)) +
                                      " is not part of the mission language; " + language::kTemporalInstead);
            }
        }
    }

    // `MAIL -> KITCHEN` is true with nothing visited: people who mean "MAIL,
    // then KITCHEN" are told so.
    void derivedTrueOnEmpty(int root) {
        const Node& r = node(root);
        if (!r.derived || r.kind != NodeKind::Or || notes_.size() >= kMaxWarnings) return;
        const std::string op = spelled(r.token);
        const bool implies = op == "->" || op == "=>" || op == "implies";
        const int l = node(r.children[0]).children[0];  // `!l` or `l & r`
        const int rr = implies ? r.children[1] : node(r.children[0]).children[1];
        auto src = [&](int n) { return oneLine(text_.substr(node(n).begin, node(n).end - node(n).begin)); };
        std::string msg = "column " + std::to_string(column(r.token)) + ": " +
                          language::quoted(oneLine(text_.substr(r.begin, r.end - r.begin))) + " is " +
                          (implies ? "an implication, true when " + src(l) + " is not visited"
                                   : "true when neither side is visited") +
                          ", so this task is done at once, with nothing visited; to visit " + src(l) + " and then " +
                          src(rr) + ", write '" + src(l) + " ; " + src(rr) + "'";
        notes_.push_back(std::move(msg));
    }

    [[noreturn]] void misplacedAlways(int always, int under) {
        const Node& a = node(always);
        const Node& u = node(under);
        std::string where;
        if (u.derived)
            where = "under " + language::quoted(spelled(u.token));
        else if (u.kind == NodeKind::Or)
            where = "under '|'";
        else if (u.kind == NodeKind::Not)
            where = "under '!'";
        else
            where = "inside atleast(...)";
        const std::string clause = oneLine(text_.substr(a.begin, a.end - a.begin));
        throw SyntaxError(column(a.token), language::quoted(clause) +
                                               " avoids sites for the whole mission, so it cannot appear " + where +
                                               " (column " + std::to_string(column(u.token)) +
                                               "); write it as a task of its own ('" + clause +
                                               " ; ...') or join it to the first task with '&'");
    }

    [[noreturn]] void laterAlways(int always, std::size_t taskNumber) {
        const Node& a = node(always);
        const std::string clause = oneLine(text_.substr(a.begin, a.end - a.begin));
        throw SyntaxError(column(a.token),
                          language::quoted(clause) + " inside task " + std::to_string(taskNumber) +
                              " would mean 'from here on', which the mission language does not have: avoid sites for "
                              "the whole mission with a task of its own ('" +
                              clause +
                              " ; ...') or in the first task, or keep them out of this task only with '!' (for "
                              "example 'B & !A')");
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
        switch (u.derived ? NodeKind::Always : u.kind) {
            case NodeKind::Always:
                where = "under " + language::quoted(spelled(u.token));
                break;
            case NodeKind::Or:
                where = "under '|'";
                break;
            case NodeKind::Not:
                where = "under '!'";
                break;
            default:
                where = "inside atleast(...)";
                break;
        }
        throw SyntaxError(column(node(next).token), marker(next) +
                                                        " opens the next task (the nested form), so it cannot appear " +
                                                        where + " (column " + std::to_string(column(u.token)) +
                                                        "); it must be a conjunct of its task, as in "
                                                        "(phi_1) & <>(phi_2)" +
                                                        atomHint(next));
    }

    // Postfix program of the tree at `root` (Next nodes already cut out).
    Task emit(int root, std::string src, std::size_t begin) {
        std::vector<Instr> program;
        std::vector<int> atoms, atomColumns;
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
                    if (l < 0) {
                        l = static_cast<int>(atoms.size());
                        atoms.push_back(nd.site);
                        atomColumns.push_back(column(nd.token));
                    }
                    program.push_back({Op::Atom, l});
                    break;
                }
                case NodeKind::Not:
                    program.push_back({Op::Not});
                    break;
                case NodeKind::AtLeast:
                    program.push_back({Op::AtLeast, nd.k, static_cast<int>(nd.children.size())});
                    break;
                case NodeKind::And:
                case NodeKind::Or:
                    break;  // emitted between the operands, below
                case NodeKind::Next:
                    throw SyntaxError(1, "internal error: nested task left in a task");
                case NodeKind::Always:
                    throw SyntaxError(1, "internal error: 'always' left in a task");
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
        Task task(std::move(program), std::move(atoms), std::move(src));
        const auto first = std::lower_bound(toks_.begin(), toks_.end(), begin,
                                            [](const Token& t, std::size_t b) { return t.begin < b; });
        task.setColumns(first == toks_.end() ? 1 : first->column, std::move(atomColumns));
        return task;
    }

    const std::string& text_;
    const std::vector<Token>& toks_;
    Ast& ast_;
    std::vector<int> local_;   // site -> local atom index in the task being emitted
    std::vector<int> parent_;  // node -> its parent in the group being read (set by find)
    std::vector<std::pair<std::size_t, std::size_t>> holes_;  // source bytes cut out of the task being read
    std::vector<int> avoided_;
    std::vector<std::string> notes_;
};

// One warning per '|' chain that has an unparenthesised '&' operand.
std::vector<std::string> mixedPrecedenceWarnings(const std::string& text, const std::vector<Token>& toks,
                                                 const Ast& ast) {
    std::vector<std::pair<int, std::string>> found;
    for (const Node& nd : ast.nodes) {
        if (nd.kind != NodeKind::Or || nd.derived) continue;  // `->` and `<->` are read as written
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
        std::string msg = "column " + std::to_string(column) +
                          ": '&' and '|' are mixed without parentheses; '&' binds "
                          "tighter than '|', so ";
        if (!reading.empty() &&
            codePoints(reading) + codePoints(std::string_view(text).substr(pos, nd.innerEnd - pos)) <= 160)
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

Mission compileMission(const std::string& text, const std::vector<std::string>& siteNames,
                       const std::vector<int>& avoid) {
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
    if (tasks.empty())
        throw SyntaxError(1,
                          "the mission has no task: 'G !A' only avoids A for the whole mission; add the tasks, as "
                          "in 'G !A ; B ; C'");
    warnings.insert(warnings.begin(), builder.notes().begin(), builder.notes().end());
    std::vector<int> allAvoided = avoid;
    for (int s : builder.avoided())
        if (std::find(allAvoided.begin(), allAvoided.end(), s) == allAvoided.end()) allAvoided.push_back(s);
    return Mission(std::move(tasks), std::move(allAvoided), siteNames, std::move(warnings));
}

}  // namespace missionplan
