// Tests of the mission language: compileMission (cpp/mission/Compiler.h).

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/Error.h"
#include "mission/Compiler.h"
#include "mission/TaskCircuit.h"

using namespace missionplan;

namespace {

// The paper's sites, plus a few with awkward names.
const std::vector<std::string> kSites{"L1", "L2",  "L3",  "R1",      "R2",   "H",  "A1",  "A2",  "A3",
                                      "S1", "S2",  "P1",  "P2",      "M1",   "M2", "O",   "C",   "L",
                                      "F",  "and", "not", "atleast", "then", "or", "Lab", "lab", "_x9"};

int site(const std::string& name) {
    for (std::size_t i = 0; i < kSites.size(); ++i)
        if (kSites[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no site " << name;
    return -1;
}

Mission compile(const std::string& text, const std::vector<int>& avoid = {}) {
    return compileMission(text, kSites, avoid);
}

std::string postfix(const std::string& text, int task = 0) { return compile(text).task(task).postfixString(kSites); }

// The column of the SyntaxError that compiling `text` throws (0 if none), and its message.
int errorColumn(const std::string& text, std::string* message = nullptr) {
    try {
        compile(text);
    } catch (const SyntaxError& e) {
        if (message) *message = e.what();
        return e.column();
    }
    return 0;
}

#define EXPECT_SYNTAX_ERROR(text, column, fragment)                                    \
    do {                                                                               \
        std::string msg_;                                                              \
        EXPECT_EQ(errorColumn(text, &msg_), column) << (text) << " -> " << msg_;       \
        EXPECT_NE(msg_.find(fragment), std::string::npos) << (text) << " -> " << msg_; \
    } while (0)

// Truth of a task when exactly the named sites were visited.
bool holds(const Task& t, const std::vector<std::string>& visited) {
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(t.numAtoms()), 0);
    for (const std::string& v : visited)
        for (int i = 0; i < t.numAtoms(); ++i)
            if (t.atoms()[static_cast<std::size_t>(i)] == site(v)) seen[static_cast<std::size_t>(i)] = 1;
    return t.evaluate(seen);
}

// Compares a task with a reference predicate on every assignment of its atoms.
void expectTruthTable(const Task& t, const std::function<bool(const std::function<bool(const char*)>&)>& ref) {
    const int n = t.numAtoms();
    ASSERT_LE(n, 16);
    for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
        std::vector<std::uint8_t> seen(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) seen[static_cast<std::size_t>(i)] = (mask >> i) & 1u;
        auto visited = [&](const char* name) {
            for (int i = 0; i < n; ++i)
                if (t.atoms()[static_cast<std::size_t>(i)] == site(name)) return seen[static_cast<std::size_t>(i)] != 0;
            return false;
        };
        EXPECT_EQ(t.evaluate(seen), ref(visited)) << t.text() << " mask " << mask;
    }
}

void expectSameMission(const std::string& a, const std::string& b) {
    const Mission ma = compile(a), mb = compile(b);
    ASSERT_EQ(ma.numTasks(), mb.numTasks()) << a << " vs " << b;
    for (int t = 0; t < ma.numTasks(); ++t) {
        EXPECT_EQ(ma.task(t).program(), mb.task(t).program()) << "task " << t << ": " << a << " vs " << b;
        EXPECT_EQ(ma.task(t).atoms(), mb.task(t).atoms()) << "task " << t << ": " << a << " vs " << b;
    }
}

}  // namespace

// ---------------------------------------------------------------------------
// Atoms, operators, precedence

TEST(Compiler, AtomSpellings) {
    for (const char* s : {"A1", "<>A1", "<> A1", "F A1", "F  A1",
                          "\xE2\x97\x87"
                          "A1",
                          "(A1)", "((<>A1))"}) {
        const Mission m = compile(s);
        ASSERT_EQ(m.numTasks(), 1) << s;
        EXPECT_EQ(m.task(0).program(), (std::vector<Instr>{{Op::Atom, 0}})) << s;
        EXPECT_EQ(m.task(0).atoms(), std::vector<int>{site("A1")}) << s;
    }
}

TEST(Compiler, OperatorSpellings) {
    for (const char* s : {"A1 & A2", "A1 && A2", "A1 and A2", "A1 \xE2\x88\xA7 A2", "A1&A2"})
        EXPECT_EQ(postfix(s), "A1 A2 &") << s;
    for (const char* s : {"A1 | A2", "A1 || A2", "A1 or A2", "A1 \xE2\x88\xA8 A2", "A1|A2"})
        EXPECT_EQ(postfix(s), "A1 A2 |") << s;
    for (const char* s : {"!A1", "~A1", "not A1",
                          "\xC2\xAC"
                          "A1",
                          "! <>A1", "not(A1)"})
        EXPECT_EQ(postfix(s), "A1 !") << s;
}

TEST(Compiler, Precedence) {
    EXPECT_EQ(postfix("A1 | A2 & A3"), "A1 A2 A3 & |");
    EXPECT_EQ(postfix("A1 & A2 | A3"), "A1 A2 & A3 |");
    EXPECT_EQ(postfix("!A1 & A2"), "A1 ! A2 &");
    EXPECT_EQ(postfix("!(A1 & A2)"), "A1 A2 & !");
    EXPECT_EQ(postfix("!!A1"), "A1 ! !");
    EXPECT_EQ(postfix("(A1 | A2) & A3"), "A1 A2 | A3 &");
    EXPECT_EQ(postfix("A1 & A2 & A3"), "A1 A2 & A3 &");  // left associative
    EXPECT_EQ(postfix("A1 & (A2 & A3)"), "A1 A2 A3 & &");
    EXPECT_EQ(postfix("A1 | A2 | A3"), "A1 A2 | A3 |");
    EXPECT_EQ(postfix("not A1 or not A2 and A3"), "A1 ! A2 ! A3 & |");
}

TEST(Compiler, DuplicateAtomsShareALocalIndex) {
    const Mission m = compile("A2 & (A1 | !A2) & <>A1");
    const Task& t = m.task(0);
    EXPECT_EQ(t.atoms(), (std::vector<int>{site("A2"), site("A1")}));
    EXPECT_EQ(
        t.program(),
        (std::vector<Instr>{
            {Op::Atom, 0}, {Op::Atom, 1}, {Op::Atom, 0}, {Op::Not}, {Op::Or}, {Op::And}, {Op::Atom, 1}, {Op::And}}));
}

TEST(Compiler, KeywordsAndAwkwardSiteNames) {
    // F is "eventually" before a site name or '(' ...
    EXPECT_EQ(postfix("F A1"), "A1");
    // ... and a site otherwise.
    EXPECT_EQ(postfix("F"), "F");
    EXPECT_EQ(postfix("F & A1"), "F A1 &");
    EXPECT_EQ(postfix("F and A1"), "F A1 &");
    EXPECT_EQ(postfix("<>F"), "F");
    EXPECT_EQ(postfix("F F"), "F");
    EXPECT_EQ(postfix("!F"), "F !");
    // After an eventually marker any word is a site name, keywords included.
    EXPECT_EQ(postfix("<>and & <>not | <>then"), "and not & then |");
    EXPECT_EQ(postfix("\xE2\x97\x87or"), "or");
    // atleast is a keyword only before '('.
    EXPECT_EQ(postfix("atleast & A1"), "atleast A1 &");
    // Bare and / or / then where a site is expected are errors with a hint.
    EXPECT_SYNTAX_ERROR("A1 & and", 6, "written <>and");
    EXPECT_SYNTAX_ERROR("or", 1, "written <>or");
    // Keywords are lower case; site names are case sensitive.
    EXPECT_SYNTAX_ERROR("A1 AND A2", 4, "expected '&', '|', ';' or the end of the text after 'A1', found 'AND'");
    EXPECT_NE(compile("Lab").task(0).atoms(), compile("lab").task(0).atoms());
    EXPECT_EQ(postfix("_x9"), "_x9");
}

TEST(Compiler, Whitespace) {
    EXPECT_EQ(postfix("  \tA1\n&\r\nA2  "), "A1 A2 &");
    EXPECT_EQ(compile("  A1 &  A2 \n").task(0).text(), "A1 &  A2");
}

// ---------------------------------------------------------------------------
// atleast

TEST(Compiler, AtLeastIsNative) {
    const Mission m = compile("atleast(2, A1, A2, A3)");
    EXPECT_EQ(m.task(0).program(),
              (std::vector<Instr>{{Op::Atom, 0}, {Op::Atom, 1}, {Op::Atom, 2}, {Op::AtLeast, 2, 3}}));
    expectTruthTable(m.task(0), [](auto v) { return v("A1") + v("A2") + v("A3") >= 2; });
}

TEST(Compiler, AtLeastWithSubformulas) {
    const Mission m = compile("atleast(2, A1 & A2, !A3, (R1 | R2), atleast(1, H, C)) | L");
    EXPECT_EQ(m.task(0).postfixString(kSites), "A1 A2 & A3 ! R1 R2 | H C atleast(1,2) atleast(2,4) L |");
    expectTruthTable(m.task(0), [](auto v) {
        const int n = (v("A1") && v("A2")) + !v("A3") + (v("R1") || v("R2")) + (v("H") || v("C"));
        return n >= 2 || v("L");
    });
    EXPECT_EQ(postfix("atleast(1, A1)"), "A1 atleast(1,1)");
    EXPECT_EQ(postfix("atleast(3, A1, A2, A3)"), "A1 A2 A3 atleast(3,3)");
    EXPECT_EQ(postfix("!atleast(1,A1,A2) & A3"), "A1 A2 atleast(1,2) ! A3 &");
}

TEST(Compiler, AtLeastLargeMDoesNotExpand) {
    std::string text = "atleast(20";
    std::vector<std::string> names;
    for (int i = 0; i < 40; ++i) names.push_back("s" + std::to_string(i));
    for (const std::string& n : names) text += ", " + n;
    text += ")";
    const Mission m = compileMission(text, names);
    EXPECT_EQ(m.task(0).program().size(), 41u);  // 40 atoms and one AtLeast, not C(40, 20) terms
}

TEST(Compiler, AtLeastErrors) {
    EXPECT_SYNTAX_ERROR("atleast(4, A1, A2, A3)", 9, "1 <= k <= m, but k is 4 and m is 3");
    EXPECT_SYNTAX_ERROR("A1 & atleast(0, A1)", 14, "k is 0");
    EXPECT_SYNTAX_ERROR("atleast(99999999999999999999, A1)", 9, "1 <= k <= m");
    EXPECT_SYNTAX_ERROR("atleast(x, A1)", 9, "expected the count k");
    EXPECT_SYNTAX_ERROR("atleast(2)", 10, "at least one operand");
    EXPECT_SYNTAX_ERROR("atleast(2 A1)", 11, "expected ',' after the count");
    EXPECT_SYNTAX_ERROR("atleast(1, A1,)", 15, "expected a site name, '(' or '!' after ','");
    EXPECT_SYNTAX_ERROR("atleast(1, A1", 1, "this 'atleast(' is never closed: missing ')' before the end of the text");
    EXPECT_SYNTAX_ERROR("atleast(1, A1 A2)", 15, "expected '&', '|', ',' or ')' after 'A1'");
    EXPECT_SYNTAX_ERROR("(A1, A2)", 4, "commas only separate the operands of atleast");
    EXPECT_SYNTAX_ERROR("A1, A2", 3, "commas only separate");
}

// ---------------------------------------------------------------------------
// Missions: ';', 'then' and the nested form

TEST(Compiler, SequentialForms) {
    for (const char* s : {"A1 ; R1 ; H", "A1 then R1 then H", "A1;R1;H", "A1 then R1 ; H", "<>A1 ; F R1 ; (H)"}) {
        const Mission m = compile(s);
        ASSERT_EQ(m.numTasks(), 3) << s;
        EXPECT_EQ(m.task(0).atoms(), std::vector<int>{site("A1")});
        EXPECT_EQ(m.task(1).atoms(), std::vector<int>{site("R1")});
        EXPECT_EQ(m.task(2).atoms(), std::vector<int>{site("H")});
    }
}

TEST(Compiler, TaskText) {
    const Mission m = compile("  (S1|S2) & !L ;  R1 | R2 then\n H  ");
    EXPECT_EQ(m.task(0).text(), "(S1|S2) & !L");
    EXPECT_EQ(m.task(1).text(), "R1 | R2");
    EXPECT_EQ(m.task(2).text(), "H");
    const Mission n = compile("<>((L1 & L2 & L3) & <>((R1|R2) & <>(H)))");
    EXPECT_EQ(n.task(0).text(), "L1 & L2 & L3");
    EXPECT_EQ(n.task(1).text(), "R1|R2");
    EXPECT_EQ(n.task(2).text(), "H");
    EXPECT_EQ(compile("A1 & <>(R1) & A2").task(0).text(), "A1 & A2");
    EXPECT_EQ(compile("<>(<>H)").task(0).text(), "<>H");
}

TEST(Compiler, NestedFormEqualsSequentialForm) {
    expectSameMission("<>((L1 & L2 & L3) & <>((R1|R2) & <>(H)))", "L1&L2&L3 ; R1|R2 ; H");
    expectSameMission("<>((A1) & <>(A2))", "A1 ; A2");
    expectSameMission("<>((A1|A2) & <>(<>H))", "A1|A2 ; H");
    expectSameMission("F((A1) & F(H))", "A1 ; H");
    expectSameMission("\xE2\x97\x87((A1) & \xE2\x97\x87(H))", "A1 ; H");
    // The nested task may be any conjunct of its group.
    expectSameMission("<>(<>((H)) & (A1 | A2))", "A1 | A2 ; H");
    expectSameMission("<>(A1 & <>(H) & A2)", "A1 & A2 ; H");
    expectSameMission("(A1 & <>(H)) & A2", "A1 & A2 ; H");
    // Without the outer <>(...) the segment itself is the group.
    expectSameMission("(A1) & <>((R1) & <>(H))", "A1 ; R1 ; H");
    // Nested form and ';' combine.
    expectSameMission("<>((A1) & <>(A2)) ; <>((R1) & <>(R2)) then H", "A1 ; A2 ; R1 ; R2 ; H");
}

TEST(Compiler, NestedFormSingleTasks) {
    // `<>(phi)` around a whole task is one task, not two.
    expectSameMission("<>(A1 | A2)", "A1 | A2");
    expectSameMission("<>(H)", "H");
    expectSameMission("<>(<>H)", "H");    // the inner <>H is an atom
    expectSameMission("<>(<>(H))", "H");  // eventually eventually H
    expectSameMission("<>((A1 & A2))", "A1 & A2");
    EXPECT_EQ(compile("<>(A1 | A2)").numTasks(), 1);
    EXPECT_EQ(compile("<>((A1) & <>(A2))").numTasks(), 2);
}

TEST(Compiler, NestedFormErrors) {
    EXPECT_SYNTAX_ERROR("A1 | <>(A2)", 6, "cannot appear under '|' (column 4)");
    EXPECT_SYNTAX_ERROR("<>((A1) | <>(A2))", 11, "under '|'");
    EXPECT_SYNTAX_ERROR("!<>(A1 & A2)", 2, "under '!' (column 1)");
    EXPECT_SYNTAX_ERROR("A1 & !<>(A2)", 7, "under '!'");
    EXPECT_SYNTAX_ERROR("atleast(1, A1, <>(A2))", 16, "inside atleast(...)");
    EXPECT_SYNTAX_ERROR("A1 & (R1 | (H & <>(A2)))", 17, "under '|' (column 10)");
    EXPECT_SYNTAX_ERROR("<>((A1) & <>(A2) & <>(A3))", 20, "only one nested task, but the one at column 11");
    EXPECT_SYNTAX_ERROR("<>(A1) & <>(A2)", 10, "write <>A2 without parentheses");
    EXPECT_SYNTAX_ERROR("F(A1) | H", 1, "'F(' opens the next task");
    EXPECT_SYNTAX_ERROR("<>!A1", 3, "expected a site name or '(' after '<>', found '!'");
    EXPECT_SYNTAX_ERROR("<>", 3, "expected a site name or '(' after '<>', found the end of the text");
    EXPECT_SYNTAX_ERROR("<><>A1", 3, "after '<>'");
}

TEST(Compiler, EmptyTasks) {
    EXPECT_SYNTAX_ERROR("", 1, "the mission is empty");
    EXPECT_SYNTAX_ERROR("   \n ", 1, "the mission is empty");
    EXPECT_SYNTAX_ERROR("A1 ; ; R1", 6, "empty task between ';' at column 4 and ';'");
    EXPECT_SYNTAX_ERROR("A1 ;", 5, "empty task after ';' at column 4");
    EXPECT_SYNTAX_ERROR("A1 then", 8, "empty task after 'then' at column 4");
    EXPECT_SYNTAX_ERROR("; A1", 1, "empty task before ';'");
    EXPECT_SYNTAX_ERROR("A1 then then R1", 9, "empty task between 'then' at column 4 and 'then'");
    EXPECT_SYNTAX_ERROR("()", 2, "expected a site name, '(' or '!' after '(', found ')'");
    EXPECT_SYNTAX_ERROR("<>()", 4, "after '('");
}

// ---------------------------------------------------------------------------
// Errors with columns

TEST(Compiler, SyntaxErrorsNameTheColumn) {
    EXPECT_SYNTAX_ERROR("A1 & ", 6, "expected a site name, '(' or '!' after '&', found the end of the text");
    EXPECT_SYNTAX_ERROR("A1 & | A2", 6, "expected a site name, '(' or '!' after '&', found '|'");
    EXPECT_SYNTAX_ERROR("& A1", 1, "at the start of the mission");
    EXPECT_SYNTAX_ERROR("A1 ; | A2", 6, "at the start of the task");
    EXPECT_SYNTAX_ERROR("A1 A2", 4, "expected '&', '|', ';' or the end of the text after 'A1', found 'A2'");
    EXPECT_SYNTAX_ERROR("(A1 A2)", 5, "expected '&', '|' or ')' after 'A1'");
    EXPECT_SYNTAX_ERROR("A1 & A2)", 8, "unbalanced ')'");
    // An unclosed '(' is reported at the '(' (in a scenario the task may go on for lines).
    EXPECT_SYNTAX_ERROR("(A1 & A2", 1, "this '(' is never closed: missing ')' before the end of the text");
    EXPECT_SYNTAX_ERROR("((A1) & (A2 ; R1)", 9, "this '(' is never closed: missing ')' before ';' at column 13");
    EXPECT_SYNTAX_ERROR("A1 !", 4, "expected '&', '|'");
    EXPECT_SYNTAX_ERROR("A1 & 3", 6, "found '3'");
    EXPECT_SYNTAX_ERROR("A1 & 3x", 6, "site names start with a letter or '_'");
    EXPECT_SYNTAX_ERROR("A1 < A2", 4, "lone '<'");
    EXPECT_SYNTAX_ERROR("A1 - A2", 4, "unexpected character '-' in the mission (implication is written '->'");
    EXPECT_SYNTAX_ERROR("A1 = A2", 4, "unexpected character '='");
    EXPECT_SYNTAX_ERROR("A1 [ A2", 4, "unexpected character '['");
    EXPECT_SYNTAX_ERROR("A1 \x01", 4, "control character U+0001");
}

TEST(Compiler, ColumnsCountCodePoints) {
    // Each of ◇ ∧ ¬ is one column although it is three or two bytes.
    EXPECT_SYNTAX_ERROR(
        "\xE2\x97\x87"
        "A1 \xE2\x88\xA7 \xC2\xAC"
        "R3",
        8, "unknown site 'R3'");
    EXPECT_SYNTAX_ERROR(
        "\xE2\x97\x87"
        "A1 \xE2\x88\xA7 ",
        7, "after '\xE2\x88\xA7'");
    EXPECT_SYNTAX_ERROR("A1 \xE2\x89\xA4 A2", 4, "unexpected character '\xE2\x89\xA4' (U+2264)");
    // Columns run through the whole mission text, across tasks and lines.
    EXPECT_SYNTAX_ERROR("A1 ;\nR1 & R3", 11, "unknown site 'R3'");
}

TEST(Compiler, InvalidUtf8) {
    EXPECT_SYNTAX_ERROR("A1 & \xFF", 6, "not valid UTF-8");
    EXPECT_SYNTAX_ERROR("A1 & \xE2\x97", 6, "not valid UTF-8");
    EXPECT_SYNTAX_ERROR("A1 & \xC0\x80", 6, "not valid UTF-8");      // overlong
    EXPECT_SYNTAX_ERROR("A1 & \xED\xA0\x80", 6, "not valid UTF-8");  // surrogate
}

TEST(Compiler, UnknownSitesAndSuggestions) {
    EXPECT_SYNTAX_ERROR("A1 & R3", 6, "unknown site 'R3'; did you mean 'R2'?");
    EXPECT_SYNTAX_ERROR("<>h", 3, "unknown site 'h'; did you mean 'H'?");  // case-insensitive match first
    EXPECT_SYNTAX_ERROR("LAB", 1, "did you mean 'Lab'?");                  // first of Lab / lab
    EXPECT_SYNTAX_ERROR("A4 | A1", 1, "did you mean 'A3'?");               // nearest digit
    EXPECT_SYNTAX_ERROR("M3", 1, "did you mean 'M2'?");
    EXPECT_SYNTAX_ERROR("Cafeteria", 1, "unknown site 'Cafeteria'");
    std::string msg;
    errorColumn("Cafeteria", &msg);
    EXPECT_EQ(msg.find("did you mean"), std::string::npos) << msg;  // C is not "reasonably close"
    errorColumn("Zebra & A1", &msg);
    EXPECT_EQ(msg.find("did you mean"), std::string::npos) << msg;
    try {
        compileMission("A1", {});
        ADD_FAILURE() << "no error";
    } catch (const SyntaxError& e) {
        EXPECT_EQ(e.column(), 1);
        EXPECT_EQ(e.field(), "mission");
    }
}

TEST(Compiler, ErrorsAreInputErrors) {
    try {
        compile("A1 &");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "mission");
        EXPECT_EQ(std::string(e.what()).rfind("mission: column 5: ", 0), 0u) << e.what();
    }
}

// ---------------------------------------------------------------------------
// Limits: depth, length

TEST(Compiler, NestingDepthIsBounded) {
    auto nested = [](int depth) {
        return std::string(static_cast<std::size_t>(depth), '(') + "A1" +
               std::string(static_cast<std::size_t>(depth), ')');
    };
    EXPECT_EQ(postfix(nested(1000)), "A1");
    EXPECT_SYNTAX_ERROR(nested(1001), 1001, "nested deeper than 1000 levels");
    EXPECT_SYNTAX_ERROR(nested(200000), 1001, "nested deeper than 1000 levels");
    std::string at;
    for (int i = 0; i < 1001; ++i) at += "atleast(1, ";
    EXPECT_SYNTAX_ERROR(at + "A1", 1000 * 11 + 1, "nested deeper");
}

TEST(Compiler, LongFlatInputIsFine) {
    std::string s(100000, '!');
    s += "A1";
    for (int i = 0; i < 50000; ++i) s += i % 2 ? "&A2" : "|A3";
    const Mission m = compile(s);
    EXPECT_EQ(m.task(0).program().size(), 100000u + 1 + 2 * 50000);
    EXPECT_EQ(m.task(0).numAtoms(), 3);
    std::string tasks = "A1";
    for (int i = 1; i < 10000; ++i) tasks += "; A1";
    EXPECT_EQ(compile(tasks).numTasks(), 10000);
    EXPECT_SYNTAX_ERROR(tasks + " ; H", static_cast<int>(tasks.size()) + 4, "at most 10000 tasks");
    // A nested form 400 tasks deep stays within the bound (2 levels are 1 '(' each).
    std::string deep;
    for (int i = 0; i < 400; ++i) deep += "<>((A1) & ";
    deep += "<>(H)";
    deep += std::string(400, ')');
    EXPECT_EQ(compile(deep).numTasks(), 401);
}

// Chains of one operator become one gate whatever their length or
// bracketing, and an atom named twice under one '|' or '&' is one input
// (issue 15: `A1 | A1 | ...` with 200,000 operands used to copy the chain
// once per operator, quadratic memory).
TEST(Compiler, LongChainsAreOneGate) {
    for (const char* op : {" | ", " & "}) {
        std::string flat = "A1";
        for (int i = 1; i < 150000; ++i) flat += std::string(op) + (i % 3 == 0 ? "A1" : i % 3 == 1 ? "A2" : "A3");
        const Task t = compile(flat).task(0);
        ASSERT_EQ(t.gates().size(), 1u) << op;
        EXPECT_EQ(t.gates()[0].threshold, std::string(op) == " | " ? 1 : 3) << op;
        for (int a = 0; a < t.numAtoms(); ++a) EXPECT_EQ(t.atomGatesEnd(a) - t.atomGatesBegin(a), 1) << op;
        // The same chain bracketed to the right, as deep as the nesting allows.
        std::string right;
        for (int i = 0; i < 999; ++i) right += std::string(i % 2 ? "A1" : "A2") + op + "(";
        right += "A3" + std::string(999, ')');
        const Task r = compile(right).task(0);
        ASSERT_EQ(r.gates().size(), 1u) << op;
        EXPECT_EQ(r.gates()[0].threshold, std::string(op) == " | " ? 1 : 3) << op;
    }
    // Under atleast a repeated atom still counts twice (local atom 0 is A1).
    const Task twice = compile("atleast(2, A1, A1, A2)").task(0);
    TaskCircuit c;
    c.reserve(2, twice.gates().size());
    c.reset(twice);
    EXPECT_TRUE(c.see(0));
    c.reset(twice);
    EXPECT_FALSE(c.see(1));
    // Distinct sub-formulas stay distinct gates: 50,000 Or gates under one And.
    std::string pairs = "(A1 | A2)";
    for (int i = 1; i < 50000; ++i) pairs += " & (A1 | A2)";
    EXPECT_EQ(compile(pairs).task(0).gates().size(), 50001u);
}

TEST(Compiler, InputLengthIsCapped) { EXPECT_THROW(compile(std::string(2u << 20, 'A')), InputError); }

TEST(Compiler, AvoidIsPassedThrough) {
    const Mission m = compile("(R1|R2) ; H", {site("L"), site("C")});
    EXPECT_EQ(m.avoid(), (std::vector<int>{site("L"), site("C")}));
    EXPECT_TRUE(m.isAvoided(site("L")));
    try {
        compile("H", {99});
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "avoid");
    }
    EXPECT_THROW(compile("H", {-1}), InputError);
}

// ---------------------------------------------------------------------------
// Warnings

TEST(Compiler, MixedPrecedenceWarns) {
    const Mission m = compile("A1 | A2 & A3");
    ASSERT_EQ(m.warnings().size(), 1u);
    EXPECT_NE(m.warnings()[0].find("column 9"), std::string::npos) << m.warnings()[0];
    EXPECT_NE(m.warnings()[0].find("reads as A1 | (A2 & A3)"), std::string::npos) << m.warnings()[0];
    EXPECT_NE(m.warnings()[0].find("parentheses"), std::string::npos);
    EXPECT_EQ(compile("A1 and A2 or A3").warnings().size(), 1u);
    for (const char* s : {"A1 | (A2 & A3)", "(A1 | A2) & A3", "A1 & A2 & A3", "A1 | A2 | A3", "!A1 | A2",
                          "atleast(1, A1 & A2, A3) | A1", "((A1&A2)|(A1&A3)|(A2&A3)) & (R1|R2) & !L"})
        EXPECT_TRUE(compile(s).warnings().empty()) << s;
    // Long formulas get a short warning; many get a bounded list.
    std::string longer = "A1 | A2 & A3";
    for (int i = 0; i < 100; ++i) longer += " | R1";
    const Mission lm = compile(longer);
    ASSERT_EQ(lm.warnings().size(), 1u);
    EXPECT_NE(lm.warnings()[0].find("'A2 & A3' is read as one operand of '|'"), std::string::npos) << lm.warnings()[0];
    std::string many = "A1";
    for (int i = 0; i < 50; ++i) many += " ; A1 | A2 & A3";
    const Mission mm = compile(many);
    ASSERT_EQ(mm.warnings().size(), 21u);
    EXPECT_NE(mm.warnings()[20].find("and 30 more"), std::string::npos) << mm.warnings()[20];
    // One warning per level, in column order.
    const Mission two = compile("(A1 & A2 | A3) ; R1 | R2 & H");
    ASSERT_EQ(two.warnings().size(), 2u);
    EXPECT_EQ(two.warnings()[0].rfind("column 5:", 0), 0u) << two.warnings()[0];
    EXPECT_EQ(two.warnings()[1].rfind("column 26:", 0), 0u) << two.warnings()[1];
}

// ---------------------------------------------------------------------------
// The paper's tasks (3)-(5) and missions (7)-(9)

TEST(Paper, Task3VisitAllLabs) {
    const Mission m = compile("<>L1 & <>L2 & <>L3");
    ASSERT_EQ(m.numTasks(), 1);
    expectTruthTable(m.task(0), [](auto v) { return v("L1") && v("L2") && v("L3"); });
    EXPECT_TRUE(m.warnings().empty());
}

TEST(Paper, Task4LiteralFormUsesUsualPrecedenceAndWarns) {
    // The paper's literal text: by the usual precedence the last '|' splits it.
    const Mission m = compile("((A1&A2)|(A1&A3)) | (A2&A3) & (R1|R2) & !L");
    ASSERT_EQ(m.warnings().size(), 1u);
    EXPECT_NE(m.warnings()[0].find("column 29"), std::string::npos) << m.warnings()[0];
    EXPECT_NE(m.warnings()[0].find("((A1&A2)|(A1&A3)) | ((A2&A3) & (R1|R2) & !L)"), std::string::npos)
        << m.warnings()[0];
    expectTruthTable(m.task(0), [](auto v) {
        return (v("A1") && v("A2")) || (v("A1") && v("A3")) || (v("A2") && v("A3") && (v("R1") || v("R2")) && !v("L"));
    });
    // So A1 and A2 alone, with no professor and in the lab, satisfy it.
    EXPECT_TRUE(holds(m.task(0), {"A1", "A2", "L"}));
}

TEST(Paper, Task4AsMeantAndWithAtLeast) {
    // "two of the three assistants and either professor, never the lab"
    const auto meant = [](auto v) { return v("A1") + v("A2") + v("A3") >= 2 && (v("R1") || v("R2")) && !v("L"); };
    const Mission a = compile("((A1&A2)|(A1&A3)|(A2&A3)) & (R1|R2) & !L");
    const Mission b = compile("atleast(2, A1, A2, A3) & (R1|R2) & !L");
    EXPECT_TRUE(a.warnings().empty());
    EXPECT_TRUE(b.warnings().empty());
    expectTruthTable(a.task(0), meant);
    expectTruthTable(b.task(0), meant);
    EXPECT_EQ(a.task(0).atoms(), b.task(0).atoms());
    EXPECT_FALSE(holds(a.task(0), {"A1", "A2", "L", "R1"}));
    EXPECT_TRUE(holds(b.task(0), {"A3", "A2", "R2"}));
    EXPECT_FALSE(a.task(0).trueOnEmpty());
}

TEST(Paper, Task5EnvelopeAndPhotocopy) {
    const Mission m = compile("(<>S1 | <>S2) & (<>P1 | <>P2)");
    expectTruthTable(m.task(0), [](auto v) { return (v("S1") || v("S2")) && (v("P1") || v("P2")); });
}

TEST(Paper, Mission7LabsThenProfessorThenHead) {
    const std::string nested = "<>((<>L1 & <>L2 & <>L3) & <>((<>R1 | <>R2) & <>(<>H)))";
    expectSameMission(nested, "L1&L2&L3 ; R1|R2 ; H");
    expectSameMission("<>((L1 & L2 & L3) & <>((R1|R2) & <>(H)))", "L1&L2&L3 ; R1|R2 ; H");
    const Mission m = compile(nested);
    ASSERT_EQ(m.numTasks(), 3);
    expectTruthTable(m.task(0), [](auto v) { return v("L1") && v("L2") && v("L3"); });
    expectTruthTable(m.task(1), [](auto v) { return v("R1") || v("R2"); });
    expectTruthTable(m.task(2), [](auto v) { return v("H"); });
}

TEST(Paper, Mission8EnvelopeStampPost) {
    const std::string seq = "(S1|S2) & (P1|P2) & !L ; (M1|M2) & !L ; O & !L";
    expectSameMission("<>(((S1|S2) & (P1|P2) & !L) & <>(((M1|M2) & !L) & <>(O & !L)))", seq);
    const Mission m = compile(seq);
    ASSERT_EQ(m.numTasks(), 3);
    expectTruthTable(m.task(0), [](auto v) { return (v("S1") || v("S2")) && (v("P1") || v("P2")) && !v("L"); });
    expectTruthTable(m.task(1), [](auto v) { return (v("M1") || v("M2")) && !v("L"); });
    expectTruthTable(m.task(2), [](auto v) { return v("O") && !v("L"); });
    EXPECT_TRUE(m.warnings().empty());
}

TEST(Paper, Mission9CafeteriaThenAvoidingIt) {
    // Fetch coffee at the cafeteria, then see either professor without going
    // back to the cafeteria, then report to the head.
    const std::string seq = "C ; (R1 | R2) & !C ; H";
    expectSameMission("<>((C) & <>(((R1 | R2) & !C) & <>(H)))", seq);
    const Mission m = compile(seq, {site("L")});
    ASSERT_EQ(m.numTasks(), 3);
    EXPECT_TRUE(holds(m.task(1), {"R2"}));
    EXPECT_FALSE(holds(m.task(1), {"R2", "C"}));
    EXPECT_EQ(m.avoid(), std::vector<int>{site("L")});
    // !<>C alone holds with nothing visited: done at once.
    EXPECT_TRUE(compile("!<>C").task(0).trueOnEmpty());
}

// ---------------------------------------------------------------------------
// Spellings from temporal logic (spec) and messages that teach (issue 14)

namespace {

const std::vector<std::string> kOffice{"MAIL", "KITCHEN", "WET", "DOCK", "OFF_E"};

Mission office(const std::string& text, const std::vector<int>& avoid = {}) {
    return compileMission(text, kOffice, avoid);
}

std::string officeError(const std::string& text, int* column = nullptr,
                        const std::vector<std::string>& sites = kOffice) {
    try {
        compileMission(text, sites);
    } catch (const SyntaxError& e) {
        if (column) *column = e.column();
        return e.what();
    }
    return "";
}

#define EXPECT_OFFICE_ERROR(text, column, fragment)                                    \
    do {                                                                               \
        int col_ = 0;                                                                  \
        const std::string msg_ = officeError(text, &col_);                             \
        EXPECT_EQ(col_, column) << (text) << " -> " << msg_;                           \
        EXPECT_NE(msg_.find(fragment), std::string::npos) << (text) << " -> " << msg_; \
    } while (0)

std::string officePostfix(const std::string& text, int task = 0) {
    return office(text).task(task).postfixString(kOffice);
}

}  // namespace

TEST(TemporalSpellings, ImplicationIsNotOr) {
    EXPECT_EQ(officePostfix("MAIL -> KITCHEN"), officePostfix("!MAIL | KITCHEN"));
    EXPECT_EQ(officePostfix("MAIL => KITCHEN"), officePostfix("!MAIL | KITCHEN"));
    EXPECT_EQ(officePostfix("MAIL implies KITCHEN"), officePostfix("!MAIL | KITCHEN"));
    const Mission m = office("MAIL -> KITCHEN");
    ASSERT_EQ(m.numTasks(), 1);
    EXPECT_EQ(m.task(0).text(), "MAIL -> KITCHEN");
    EXPECT_TRUE(m.task(0).trueOnEmpty());  // nothing visited: MAIL was not, so the implication holds
    // `->` is not a mix of '&' and '|' as written; but a user who meant "MAIL, then KITCHEN" is told.
    ASSERT_EQ(m.warnings().size(), 1u);
    EXPECT_EQ(m.warnings()[0],
              "column 6: 'MAIL -> KITCHEN' is an implication, true when MAIL is not visited, so this "
              "task is done at once, with nothing visited; to visit MAIL and then KITCHEN, write "
              "'MAIL ; KITCHEN'");
    EXPECT_TRUE(office("DOCK ; (MAIL | WET) & (MAIL -> KITCHEN)").warnings().empty());  // not done at once
    EXPECT_EQ(office("MAIL <-> KITCHEN").warnings().size(), 1u);
}

TEST(TemporalSpellings, EquivalenceIsBothOrNeither) {
    const std::string expected = officePostfix("(MAIL & KITCHEN) | (!MAIL & !KITCHEN)");
    EXPECT_EQ(officePostfix("MAIL <-> KITCHEN"), expected);
    EXPECT_EQ(officePostfix("MAIL <=> KITCHEN"), expected);
    EXPECT_EQ(officePostfix("MAIL iff KITCHEN"), expected);
    const Task t = office("MAIL <-> KITCHEN").task(0);
    auto truth = [&](bool mail, bool kitchen) { return t.evaluate(std::vector<std::uint8_t>{mail, kitchen}); };
    EXPECT_TRUE(truth(false, false));
    EXPECT_TRUE(truth(true, true));
    EXPECT_FALSE(truth(true, false));
    EXPECT_FALSE(truth(false, true));
}

TEST(TemporalSpellings, PrecedenceAndAssociativity) {
    // Looser than '|': `a | b -> c` is `(a | b) -> c`.
    EXPECT_EQ(officePostfix("MAIL | WET -> DOCK"), officePostfix("!(MAIL | WET) | DOCK"));
    EXPECT_EQ(officePostfix("MAIL & WET -> DOCK"), officePostfix("!(MAIL & WET) | DOCK"));
    // '->' associates to the right.
    EXPECT_EQ(officePostfix("MAIL -> WET -> DOCK"), officePostfix("!MAIL | (!WET | DOCK)"));
    // '<->' is looser than '->'.
    EXPECT_EQ(officePostfix("MAIL <-> WET -> DOCK"), officePostfix("MAIL <-> (WET -> DOCK)"));
    EXPECT_EQ(officePostfix("MAIL -> WET ; DOCK", 1), officePostfix("DOCK"));
    // '<->' does not chain.
    EXPECT_OFFICE_ERROR("MAIL <-> WET <-> DOCK", 14, "'<->' does not chain: add parentheses");
    EXPECT_EQ(officePostfix("(MAIL <-> WET) <-> DOCK"), officePostfix("(MAIL <-> WET) <-> DOCK"));
    EXPECT_OFFICE_ERROR("MAIL ->", 8, "after '->', found the end of the text");
    EXPECT_OFFICE_ERROR("MAIL < KITCHEN", 6, "expected '<>' (eventually) or '<->'");
}

TEST(TemporalSpellings, AlwaysNotIsAvoid) {
    // The issue's case: `G !WET & F MAIL` was "unknown site 'G'".
    const Mission m = office("G !WET & F MAIL");
    ASSERT_EQ(m.numTasks(), 1);
    EXPECT_EQ(m.task(0).atoms(), std::vector<int>{0});
    EXPECT_EQ(m.task(0).text(), "F MAIL");
    EXPECT_EQ(m.avoid(), std::vector<int>{2});
    for (const char* s : {"[] !WET ; MAIL", "always not WET ; MAIL", "G ~WET ; MAIL", "G \xC2\xACWET ; MAIL",
                          "MAIL ; G !WET", "G(!WET) ; MAIL", "[]!WET & MAIL", "MAIL & G !WET", "(G !WET) & MAIL"}) {
        const Mission a = office(s);
        ASSERT_EQ(a.numTasks(), 1) << s;
        EXPECT_EQ(a.task(0).atoms(), std::vector<int>{0}) << s;
        EXPECT_EQ(a.avoid(), std::vector<int>{2}) << s;
    }
    // Several sites, with the avoid list given too (no duplicates), anywhere as an item of its own.
    const Mission b = office("MAIL ; G (!WET & !DOCK) ; KITCHEN", {2});
    ASSERT_EQ(b.numTasks(), 2);
    EXPECT_EQ(b.avoid(), (std::vector<int>{2, 3}));
    EXPECT_TRUE(b.isAvoided(3));
    const Mission c = office("G !WET & G !DOCK & MAIL & KITCHEN ; DOCK | MAIL");
    ASSERT_EQ(c.numTasks(), 2);
    EXPECT_EQ(c.task(0).text(), "MAIL & KITCHEN");
    EXPECT_EQ(c.avoid(), (std::vector<int>{2, 3}));
    // In the nested form, a conjunct of the outermost group.
    const Mission d = office("<>((G !WET & MAIL) & <>(KITCHEN))");
    ASSERT_EQ(d.numTasks(), 2);
    EXPECT_EQ(d.avoid(), std::vector<int>{2});
    EXPECT_EQ(d.task(0).text(), "MAIL");
    // An avoided site the mission needs makes its task unsatisfiable (reported by the solvers).
    EXPECT_EQ(office("G !WET ; WET").firstUnsatisfiableTask(), 0);
}

TEST(TemporalSpellings, AlwaysElsewhereIsAnError) {
    EXPECT_OFFICE_ERROR("MAIL | G !WET", 8,
                        "'G !WET' avoids sites for the whole mission, so it cannot appear under '|'");
    EXPECT_OFFICE_ERROR("!(G !WET) & MAIL", 3, "under '!'");
    EXPECT_OFFICE_ERROR("MAIL -> G !WET", 9, "under '->'");
    EXPECT_OFFICE_ERROR("MAIL ; KITCHEN & G !WET", 18, "inside task 2 would mean 'from here on'");
    EXPECT_OFFICE_ERROR("G MAIL", 1, "'G' (always) is accepted only before negated sites: 'G !WET' avoids WET");
    EXPECT_OFFICE_ERROR("[] (MAIL | !WET) ; KITCHEN", 1, "'[]' applied to '(MAIL | !WET)' is not part of");
    EXPECT_OFFICE_ERROR("[]<>MAIL", 1, "'[]' (always) is accepted only before negated sites");
    EXPECT_OFFICE_ERROR("G !WET", 1, "the mission has no task");
    // The issue's case: `[]` gave "unexpected character '['".
    EXPECT_OFFICE_ERROR("[]", 3, "expected a negated site after '[]' (always), as in '[] !WET'");
    EXPECT_OFFICE_ERROR("MAIL & []", 10, "expected a negated site after '[]'");
    EXPECT_OFFICE_ERROR("<>[] !WET", 3, "'eventually always' is not part of the mission language");
}

TEST(TemporalSpellings, OtherOperatorsAreNamedWithWhatToWrite) {
    // The issue's case: `!KITCHEN U MAIL` was "expected '&', '|', ';' or the end of the text".
    EXPECT_OFFICE_ERROR("!KITCHEN U MAIL", 10,
                        "'U' (until) is not part of the mission language; to reach MAIL without visiting KITCHEN on "
                        "the way, write the task 'MAIL & !KITCHEN'");
    EXPECT_OFFICE_ERROR("MAIL U KITCHEN", 6,
                        "'U' (until) is not part of the mission language; write the tasks in order with ';'");
    EXPECT_OFFICE_ERROR("MAIL R KITCHEN", 6, "'R' (release) is not part of the mission language");
    EXPECT_OFFICE_ERROR("MAIL W KITCHEN", 6, "'W' (weak until)");
    EXPECT_OFFICE_ERROR("MAIL M KITCHEN", 6, "'M' (strong release)");
    EXPECT_OFFICE_ERROR("X MAIL", 1, "'X' (next) is not part of the mission language");
    EXPECT_OFFICE_ERROR("MAIL & X KITCHEN", 8, "'X' (next)");
    EXPECT_OFFICE_ERROR("MAIL \xE2\x86\x92 KITCHEN", 6, "implication is written '->'");
    EXPECT_OFFICE_ERROR("\xE2\x96\xA1 !WET", 1, "'always' is written '[]' or 'G'");
}

TEST(TemporalSpellings, OperatorLettersMayStillBeSites) {
    const std::vector<std::string> sites{"G", "U", "X", "R", "W", "M", "A"};
    EXPECT_EQ(compileMission("G & U ; X | R ; W ; M", sites).numTasks(), 4);
    EXPECT_EQ(compileMission("G", sites).task(0).atoms(), std::vector<int>{0});
    EXPECT_EQ(compileMission("A & X", sites).task(0).atoms(), (std::vector<int>{6, 2}));
    // Before an operand, G is the operator; between two operands, U is.
    const Mission m = compileMission("G !A ; U", sites);
    EXPECT_EQ(m.avoid(), std::vector<int>{6});
    int col = 0;
    EXPECT_NE(officeError("A U G", &col, sites).find("'U' (until)"), std::string::npos);
    EXPECT_EQ(col, 3);
    // Unknown as a site where a site stands: says what the letter is in LTL.
    EXPECT_OFFICE_ERROR("MAIL & G", 8, "unknown site 'G': 'G' (always) is not part of the mission language here");
}

TEST(MessagesThatTeach, DidYouMeanCaseTranspositionAndEditDistance) {
    EXPECT_OFFICE_ERROR("MIAL", 1, "unknown site 'MIAL'; did you mean 'MAIL'?");         // transposition
    EXPECT_OFFICE_ERROR("DOCK ; mail", 8, "unknown site 'mail'; did you mean 'MAIL'?");  // case
    EXPECT_OFFICE_ERROR("KITCEHN", 1, "did you mean 'KITCHEN'?");
    EXPECT_OFFICE_ERROR("KICHEN", 1, "did you mean 'KITCHEN'?");  // deletion
    EXPECT_OFFICE_ERROR("off_e", 1, "did you mean 'OFF_E'?");
    EXPECT_EQ(officeError("GARDEN").find("did you mean"), std::string::npos);
}

TEST(MessagesThatTeach, TasksKnowTheirColumns) {
    // So "task 2 needs the avoided site WET" can point at WET, not at column 1.
    const Mission m = office("MAIL ; WET", {2});
    EXPECT_EQ(m.firstUnsatisfiableTask(), 1);
    EXPECT_EQ(m.task(0).column(), 1);
    EXPECT_EQ(m.task(1).column(), 8);
    EXPECT_EQ(m.task(1).atomColumns(), std::vector<int>{8});
    const Mission n = office("  (MAIL | DOCK) & !WET ;\n KITCHEN & MAIL");
    EXPECT_EQ(n.task(0).column(), 3);
    EXPECT_EQ(n.task(0).atomColumns(), (std::vector<int>{4, 11, 20}));
    EXPECT_EQ(n.task(1).column(), 27);
    EXPECT_EQ(n.task(1).atomColumns(), (std::vector<int>{27, 37}));
    EXPECT_EQ(office("G !WET & DOCK ; MAIL").task(0).column(), 10);
}
