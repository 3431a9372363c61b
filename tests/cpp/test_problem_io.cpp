// Problem JSON: round trips, a precise field name for every malformed field,
// line/column for JSON syntax errors. (The result JSON: test_result_io.cpp.)

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "common/Error.h"
#include "json_support.h"
#include "problem/ProblemIO.h"

using missionplan::InputError;
using missionplan::Problem;
using missionplan::test_support::keys;
using missionplan::test_support::specExample;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// tests/data/, found from this file's path (CMake compiles with absolute paths).
const std::string kDataDir = [] {
    const std::string f = __FILE__;
    const auto slash = f.find_last_of('/');
    return (slash == std::string::npos ? std::string(".") : f.substr(0, slash)) + "/../data/";
}();

json coordinateExample() {
    return json::parse(R"({
      "schema": "missionplan.problem/1",
      "sites": ["Dock", "Kitchen", "Lab"],
      "start": [0, 0],
      "coordinates": [[0, 0], [3, 4], [6, 8]],
      "mission": "<>Kitchen & <>Lab ; <>Dock",
      "avoid": ["Dock"]
    })");
}

struct Caught {
    bool thrown = false;
    std::string field, reason, what;
};

Caught fromJson(const json& j) {
    Caught c;
    try {
        missionplan::problemFromJson(j);
    } catch (const InputError& e) {
        c = {true, e.field(), e.reason(), e.what()};
    }
    return c;
}

Caught fromFile(const std::string& path) {
    Caught c;
    try {
        missionplan::readProblemFile(path);
    } catch (const InputError& e) {
        c = {true, e.field(), e.reason(), e.what()};
    }
    return c;
}

// Writes `text` to a fresh temporary file and returns its path.
std::string writeTemp(const std::string& name, const std::string& text) {
    const std::string path = testing::TempDir() + "missionplan_io_" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

#define EXPECT_FIELD_ERROR(j, expectedField, reasonPart)                                     \
    do {                                                                                     \
        const Caught c_ = fromJson(j);                                                       \
        ASSERT_TRUE(c_.thrown) << "no error for " << (j).dump();                             \
        EXPECT_EQ(c_.field, expectedField) << c_.what;                                       \
        EXPECT_TRUE(contains(c_.reason, reasonPart)) << c_.what << " lacks: " << reasonPart; \
    } while (0)

}  // namespace

// ---------------------------------------------------------------------------
// Round trips

TEST(ProblemIO, MatrixRoundTrip) {
    const json in = specExample();
    const Problem p = missionplan::problemFromJson(in);
    EXPECT_EQ(p.numSites(), 3);
    EXPECT_DOUBLE_EQ(p.costs().startCost(1), 2.5);
    EXPECT_DOUBLE_EQ(p.costs().at(2, 0), 3.0);
    const ordered_json out = missionplan::problemToJson(p);
    EXPECT_EQ(keys(out), (std::vector<std::string>{"schema", "sites", "start_costs", "costs", "mission", "avoid"}));
    EXPECT_EQ(json(out), in);  // numbers compare by value (0 == 0.0)
    const Problem again = missionplan::problemFromJson(out);
    EXPECT_EQ(again.costs().costs(), p.costs().costs());
    EXPECT_EQ(again.missionText(), p.missionText());
}

TEST(ProblemIO, CoordinatesRoundTripKeepsTheCoordinatesForm) {
    const json in = coordinateExample();
    const Problem p = missionplan::problemFromJson(in);
    EXPECT_DOUBLE_EQ(p.costs().startCost(1), 5.0);
    EXPECT_DOUBLE_EQ(p.costs().at(1, 2), 5.0);
    const ordered_json out = missionplan::problemToJson(p);
    EXPECT_EQ(keys(out), (std::vector<std::string>{"schema", "sites", "start", "coordinates", "mission", "avoid"}));
    EXPECT_EQ(json(out), in);
}

TEST(ProblemIO, AvoidDefaultsToEmptyAndMetadataKeysAreAllowed) {
    json j = specExample();
    j.erase("avoid");
    j["name"] = "example";
    j["description"] = "the spec's example";
    j["comment"] = 42;
    j["x-generator"] = {{"tool", "hand"}};
    const Problem p = missionplan::problemFromJson(j);
    EXPECT_TRUE(p.avoidNames().empty());
    EXPECT_EQ(missionplan::problemToJson(p)["avoid"], ordered_json::array());
}

TEST(ProblemIO, ReadsFixtureFiles) {
    EXPECT_EQ(missionplan::readProblemFile(kDataDir + "cli_small.json").numSites(), 3);
    const Problem c = missionplan::readProblemFile(kDataDir + "io_coordinates.json");
    EXPECT_TRUE(c.start().has_value());
    EXPECT_DOUBLE_EQ(c.costs().at(0, 2), 10.0);
}

// ---------------------------------------------------------------------------
// Schema and keys

TEST(ProblemIO, SchemaIsRequired) {
    json j = specExample();
    j.erase("schema");
    EXPECT_FIELD_ERROR(j, "schema", "missing");
    j["schema"] = "missionplan.problem/2";
    EXPECT_FIELD_ERROR(j, "schema", "unsupported schema \"missionplan.problem/2\"");
    j["schema"] = 1;
    EXPECT_FIELD_ERROR(j, "schema", "got number");
    EXPECT_FIELD_ERROR(json::array(), "", "JSON object");
}

TEST(ProblemIO, UnknownKeyIsNamedWithASuggestion) {
    json j = specExample();
    j["start_cost"] = j["start_costs"];
    EXPECT_FIELD_ERROR(j, "start_cost", "did you mean \"start_costs\"");
    j = specExample();
    j["frobnicate"] = 1;
    EXPECT_FIELD_ERROR(j, "frobnicate", "unknown key");
}

TEST(ProblemIO, CostFormsCannotBeMixedAndOneIsNeeded) {
    json j = specExample();
    j["start"] = {0, 0};
    EXPECT_FIELD_ERROR(j, "start", "cannot be combined with \"start_costs\"");
    j = coordinateExample();
    j["costs"] = specExample()["costs"];
    EXPECT_FIELD_ERROR(j, "start", "cannot be combined with \"costs\"");
    j = specExample();
    j.erase("start_costs");
    j.erase("costs");
    EXPECT_FIELD_ERROR(j, "costs", "either \"start_costs\" and \"costs\"");
    j = specExample();
    j.erase("costs");
    EXPECT_FIELD_ERROR(j, "costs", "missing");
    j = specExample();
    j.erase("start_costs");
    EXPECT_FIELD_ERROR(j, "start_costs", "missing");
    j = coordinateExample();
    j.erase("start");
    EXPECT_FIELD_ERROR(j, "start", "missing");
    j = coordinateExample();
    j.erase("coordinates");
    EXPECT_FIELD_ERROR(j, "coordinates", "missing");
}

// ---------------------------------------------------------------------------
// Each malformed field is named precisely

TEST(ProblemIO, SitesErrors) {
    json j = specExample();
    j.erase("sites");
    EXPECT_FIELD_ERROR(j, "sites", "missing");
    j["sites"] = "A1 A2 R1";
    EXPECT_FIELD_ERROR(j, "sites", "expected an array of site names, got string");
    j["sites"] = {"A1", 7, "R1"};
    EXPECT_FIELD_ERROR(j, "sites[1]", "got number");
    j["sites"] = {"A1", "A1", "R1"};
    EXPECT_FIELD_ERROR(j, "sites[1]", "duplicate");
    j["sites"] = {"1A", "A2", "R1"};
    EXPECT_FIELD_ERROR(j, "sites[0]", "not a valid site name");
}

TEST(ProblemIO, StartCostErrors) {
    json j = specExample();
    j["start_costs"] = {4.0, 2.5};
    EXPECT_FIELD_ERROR(j, "start_costs", "expected 3 entries");
    j["start_costs"] = {4.0, nullptr, 7.0};
    EXPECT_FIELD_ERROR(j, "start_costs[1]", "expected a number, got null");
    j["start_costs"] = {4.0, true, 7.0};
    EXPECT_FIELD_ERROR(j, "start_costs[1]", "got boolean");
    j["start_costs"] = {4.0, 2.5, -7.0};
    EXPECT_FIELD_ERROR(j, "start_costs[2]", "cost must be >= 0 (got -7)");
    j["start_costs"] = {4.0, std::numeric_limits<double>::infinity(), 7.0};
    EXPECT_FIELD_ERROR(j, "start_costs[1]", "must be finite");
    j["start_costs"] = {4.0, std::nan(""), 7.0};
    EXPECT_FIELD_ERROR(j, "start_costs[1]", "must be finite");
    j["start_costs"] = {{"a", 1}};
    EXPECT_FIELD_ERROR(j, "start_costs", "got object");
}

TEST(ProblemIO, CostMatrixErrors) {
    json j = specExample();
    j["costs"][2][1] = -2;
    EXPECT_FIELD_ERROR(j, "costs[2][1]", "cost must be >= 0");
    j = specExample();
    j["costs"][2][1] = "2";
    EXPECT_FIELD_ERROR(j, "costs[2][1]", "expected a number, got string");
    j = specExample();
    j["costs"][2][1] = nullptr;
    EXPECT_FIELD_ERROR(j, "costs[2][1]", "got null");
    j = specExample();
    j["costs"][0][1] = 1e308 * 10;  // inf
    EXPECT_FIELD_ERROR(j, "costs[0][1]", "must be finite");
    j = specExample();
    j["costs"][1] = 5;
    EXPECT_FIELD_ERROR(j, "costs[1]", "got number");
    j = specExample();
    j["costs"][1] = {1.5, 0};
    EXPECT_FIELD_ERROR(j, "costs[1]", "expected 3 entries, got 2");
    j = specExample();
    j["costs"].erase(2);
    EXPECT_FIELD_ERROR(j, "costs", "expected 3 rows");
    j = specExample();
    j["costs"] = "none";
    EXPECT_FIELD_ERROR(j, "costs", "got string");
    j = specExample();
    j["costs"][1][1] = 1;
    EXPECT_FIELD_ERROR(j, "costs[1][1]", "c(a, a) must be 0");
    // Large costs are allowed up to 1e15; beyond, plan sums could overflow.
    j = specExample();
    j["costs"][0][1] = 1e15;
    EXPECT_NO_THROW(missionplan::problemFromJson(j));
    j["costs"][0][1] = 1e300;
    EXPECT_FIELD_ERROR(j, "costs[0][1]", "at most 1e15");
}

TEST(ProblemIO, CoordinateErrors) {
    json j = coordinateExample();
    j["start"] = {0, 0, 0};
    EXPECT_FIELD_ERROR(j, "start", "expected a point [x, y] (2 numbers), got 3 entries");
    j["start"] = {0, nullptr};
    EXPECT_FIELD_ERROR(j, "start[1]", "got null");
    j = coordinateExample();
    j["coordinates"][1][0] = "3";
    EXPECT_FIELD_ERROR(j, "coordinates[1][0]", "got string");
    j = coordinateExample();
    j["coordinates"][2] = 6;
    EXPECT_FIELD_ERROR(j, "coordinates[2]", "got number");
    j = coordinateExample();
    j["coordinates"].erase(0);
    EXPECT_FIELD_ERROR(j, "coordinates", "expected 3 points");
}

TEST(ProblemIO, MissionAndAvoidErrors) {
    json j = specExample();
    j.erase("mission");
    EXPECT_FIELD_ERROR(j, "mission", "missing");
    j["mission"] = {"A1"};
    EXPECT_FIELD_ERROR(j, "mission", "got array");
    j["mission"] = "<>A1 ; <>Q9";
    EXPECT_FIELD_ERROR(j, "mission", "Q9");
    j = specExample();
    j["avoid"] = "A1";
    EXPECT_FIELD_ERROR(j, "avoid", "got string");
    j["avoid"] = {nullptr};
    EXPECT_FIELD_ERROR(j, "avoid[0]", "got null");
    j["avoid"] = {"A1", "Z"};
    EXPECT_FIELD_ERROR(j, "avoid[1]", "unknown site 'Z'");
    j["avoid"] = {"a1"};  // "did you mean", by the mission compiler's rule
    EXPECT_FIELD_ERROR(j, "avoid[0]", "unknown site 'a1'; did you mean 'A1'?");
}

// ---------------------------------------------------------------------------
// Files

TEST(ProblemIO, MissingFileNamesThePath) {
    const std::string path = testing::TempDir() + "missionplan_io_does_not_exist.json";
    const Caught c = fromFile(path);
    ASSERT_TRUE(c.thrown);
    EXPECT_EQ(c.field, path);
    EXPECT_TRUE(contains(c.reason, "cannot open file")) << c.what;
    EXPECT_TRUE(fromFile(testing::TempDir()).thrown);  // a directory
}

TEST(ProblemIO, SyntaxErrorHasLineAndColumn) {
    // The comma after line 3 is missing: the error is at the string on line 4.
    const std::string path = kDataDir + "io_syntax_error.json";
    const Caught c = fromFile(path);
    ASSERT_TRUE(c.thrown);
    EXPECT_EQ(c.field, path);
    EXPECT_EQ(c.reason.rfind("line 4, column 3: ", 0), 0u) << c.what;
    EXPECT_TRUE(contains(c.reason, "unexpected string literal")) << c.what;
    EXPECT_FALSE(contains(c.reason, "json.exception")) << c.what;
    EXPECT_EQ(c.what.rfind(path + ": line 4, column 3: ", 0), 0u) << c.what;
}

TEST(ProblemIO, SyntaxErrorPositions) {
    struct Case {
        const char* text;
        const char* prefix;
    };
    const Case cases[] = {
        {"", "line 1, column 1: "},
        {"{\n  \"schema\": tru\n}", "line 2, column "},
        {"{\"a\": [1, 2,]}", "line 1, column 13: "},
        {"{}\n}", "line 2, column 1: "},
        {"{\n \"costs\": [1e400]\n}", "line 2, column 12: "},  // overflow: points at the number
        {"{\"é\": x}", "line 1, column 7: "},                  // columns count code points
        {"{\"a\": \"\xff\"}", "line 1, column "},              // invalid UTF-8
    };
    int i = 0;
    for (const Case& k : cases) {
        const std::string path = writeTemp("syntax" + std::to_string(i++) + ".json", k.text);
        const Caught c = fromFile(path);
        ASSERT_TRUE(c.thrown) << k.text;
        EXPECT_EQ(c.field, path);
        EXPECT_EQ(c.reason.rfind(k.prefix, 0), 0u) << "text: " << k.text << "\nmessage: " << c.what;
    }
}

TEST(ProblemIO, SyntaxErrorMessageIsValidUtf8) {
    const std::string path = writeTemp("bad_utf8.json", "{\"mission\": \"A \xff\"}");
    const Caught c = fromFile(path);
    ASSERT_TRUE(c.thrown);
    EXPECT_EQ(c.what.find('\xff'), std::string::npos) << c.what;
    EXPECT_TRUE(contains(c.what, "\xEF\xBF\xBD")) << c.what;  // U+FFFD in its place
}

TEST(ProblemIO, FieldErrorsInFilesArePrefixedWithThePath) {
    const std::string path = kDataDir + "cli_bad_cost.json";
    const Caught c = fromFile(path);
    ASSERT_TRUE(c.thrown);
    EXPECT_EQ(c.field, path + ": costs[2][1]");
    EXPECT_EQ(c.what.rfind(path + ": costs[2][1]: cost must be >= 0", 0), 0u) << c.what;
}

// The text reader the Python front end calls (readProblemFile adds the path).
TEST(ProblemIO, ParseProblemTextErrorsHaveNoField) {
    try {
        missionplan::parseProblemText("{\n  \"sites\": @\n}", "p.json");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "");
        EXPECT_EQ(e.reason().rfind("line 2, column 12: ", 0), 0u) << e.what();
    }
    try {
        missionplan::parseProblemText("site A: 1 2\nmission: A\n", "office.mission");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "");
        EXPECT_TRUE(contains(e.reason(), "'missionplan plan office.mission'")) << e.what();
    }
    // A byte order mark is skipped, as in a file.
    const json j = missionplan::parseProblemText("\xEF\xBB\xBF" + specExample().dump(), "p.json");
    EXPECT_EQ(missionplan::problemFromJson(j).numSites(), 3);
}

TEST(ProblemIO, MetadataKeys) {
    for (const char* k : {"name", "description", "comment", "x-", "x-origin"})
        EXPECT_TRUE(missionplan::isProblemMetadataKey(k)) << k;
    for (const char* k : {"schema", "sites", "costs", "Name", "x", "X-a", ""})
        EXPECT_FALSE(missionplan::isProblemMetadataKey(k)) << k;
}

TEST(ProblemIO, TooManySitesIsRefusedBeforeTheCosts) {
    json j = specExample();
    json sites = json::array();
    for (int i = 0; i < 5001; ++i) sites.push_back("S" + std::to_string(i));
    j["sites"] = sites;  // the 3 x 3 matrix is not read: the count is checked first
    EXPECT_FIELD_ERROR(j, "sites", "too many sites (5001; the limit is 5000)");
}
