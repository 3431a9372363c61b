#include "problem/ProblemIO.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <unordered_set>

#include "common/Error.h"
#include "common/Limits.h"
#include "common/Suggest.h"
#include "problem/JsonFields.h"

namespace missionplan {

using nlohmann::json;
using nlohmann::ordered_json;
using namespace json_fields;

namespace {

const char* const kKnownKeys[] = {"schema",  "sites", "start_costs", "costs",       "start",  "coordinates",
                                  "mission", "avoid", "name",        "description", "comment"};

std::string fmt(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

// Entry i of the cost array `field`. A matrix has n^2 of them: the field's
// name ("costs[2][1]") is only made for a message.
double cost(const json& v, const std::string& field, std::size_t i) {
    if (v.is_number()) {
        const double d = v.get<double>();
        if (std::isfinite(d) && d >= 0) return d;
    }
    const std::string name = idx(field, i);
    const double d = number(v, name, "cost");
    if (d < 0) throw InputError(name, "cost must be >= 0 (got " + fmt(d) + ")");
    return d;
}

const json& array(const json& v, const std::string& field, const std::string& expected) {
    if (!v.is_array()) wrongType(field, expected, v);
    return v;
}

std::array<double, 2> point(const json& v, const std::string& field) {
    if (!v.is_array()) wrongType(field, "a point [x, y]", v);
    if (v.size() != 2)
        throw InputError(field, "expected a point [x, y] (2 numbers), got " + std::to_string(v.size()) + " entries");
    return {number(v[0], idx(field, 0), "coordinate"), number(v[1], idx(field, 1), "coordinate")};
}

void checkKeys(const json& j) {
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& key = it.key();
        if (isProblemMetadataKey(key)) continue;
        if (std::find(std::begin(kKnownKeys), std::end(kKnownKeys), key) != std::end(kKnownKeys)) continue;
        std::string hint;
        std::size_t best = 3;
        for (const char* k : kKnownKeys) {
            const std::size_t d = editDistance(key, k);
            if (d < best) best = d, hint = k;
        }
        std::string reason = "unknown key";
        if (!hint.empty()) reason += " (did you mean " + inQuotes(hint) + "?)";
        reason += "; metadata keys must be \"name\", \"description\", \"comment\" or start with \"x-\"";
        throw InputError(key, reason);
    }
}

// Replaces each byte that is not part of a well-formed UTF-8 sequence by
// U+FFFD: nlohmann quotes the bytes it last read, and a message must stay
// valid text (pybind11 turns it into a Python str).
std::string validUtf8(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size();) {
        const auto b = static_cast<unsigned char>(s[i]);
        std::size_t len = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
        bool ok = len > 0 && i + len <= s.size();
        for (std::size_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
        if (ok) {
            out.append(s, i, len);
            i += len;
        } else {
            out += "\xEF\xBF\xBD";
            ++i;
        }
    }
    return out;
}

// Strips nlohmann's "[json.exception.parse_error.101] parse error at line 1,
// column 6: " so only the reason is left; we compute the position ourselves.
std::string jsonReason(const std::string& what) {
    std::string r = what;
    if (!r.empty() && r[0] == '[') {
        const auto close = r.find("] ");
        if (close != std::string::npos) r = r.substr(close + 2);
    }
    if (r.rfind("parse error", 0) == 0) {
        const auto colon = r.find(": ");
        if (colon != std::string::npos) r = r.substr(colon + 2);
    }
    return r;
}

// Line and column (both 1-based; the column counts UTF-8 code points) of the
// 0-based byte offset `at` in `text`.
std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t at) {
    at = std::min(at, text.size());
    std::size_t line = 1, lineStart = 0;
    for (std::size_t i = 0; i < at; ++i)
        if (text[i] == '\n') ++line, lineStart = i + 1;
    std::size_t column = 1;
    for (std::size_t i = lineStart; i < at; ++i)
        if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;
    return {line, column};
}

// Builds the DOM like nlohmann's parser, but records where an error happened
// instead of throwing: the number-overflow error (406) carries no position in
// its message, and we want one message format for every syntax error.
//
// It also refuses what nlohmann would accept: nesting deeper than
// limits::kMaxJsonDepth, and a key given twice in one object (nlohmann, like
// most JSON parsers, would keep the last one silently). This is the one
// problem reader: the Python front end calls it too (parseProblemText).
struct LocatingParser : nlohmann::detail::json_sax_dom_parser<json> {
    using Base = nlohmann::detail::json_sax_dom_parser<json>;
    explicit LocatingParser(json& root) : Base(root, false) {}

    bool start_object(std::size_t n) {
        keys_.emplace_back();
        return deeper() && Base::start_object(n);
    }
    bool end_object() {
        keys_.pop_back();
        return Base::end_object();
    }
    bool start_array(std::size_t n) {
        keys_.emplace_back();  // unused: keeps one entry per open container
        return deeper() && Base::start_array(n);
    }
    bool end_array() {
        keys_.pop_back();
        return Base::end_array();
    }
    bool key(json::string_t& k) {
        if (!keys_.back().insert(k).second) {
            structural = true;
            reason = "duplicate key \"" + validUtf8(k) + "\" in a JSON object (each key may appear only once)";
            return false;
        }
        return Base::key(k);
    }

    template <class Exception>
    bool parse_error(std::size_t position, const std::string& token, const Exception& ex) {
        failed = true;
        position_ = position;
        token_ = token;
        overflow_ = ex.id == 406;
        reason = validUtf8(jsonReason(ex.what()));
        return false;
    }

    // Byte offset (0-based) to report. nlohmann's position counts the bytes
    // read, so position - 1 is the last byte read. For a whole unexpected
    // token (a number that overflows, a string or number where something else
    // was expected: typically a missing comma) point at the token's start,
    // as Python's json module does.
    std::size_t offset(const std::string& text) const {
        const std::size_t last = position_ > 0 ? position_ - 1 : 0;
        const bool wholeToken = overflow_ || reason.find("unexpected string literal") != std::string::npos ||
                                reason.find("unexpected number literal") != std::string::npos;
        if (wholeToken && !token_.empty() && token_.size() <= position_ &&
            text.compare(position_ - token_.size(), token_.size(), token_) == 0)
            return position_ - token_.size();
        return last;
    }

    bool failed = false;
    bool structural = false;  // refused by the checks above: no position to report
    std::string reason;

private:
    bool deeper() {
        if (keys_.size() <= static_cast<std::size_t>(limits::kMaxJsonDepth)) return true;
        structural = true;
        reason = "JSON nested deeper than " + std::to_string(limits::kMaxJsonDepth) + " levels";
        return false;
    }

    std::vector<std::unordered_set<std::string>> keys_;
    std::size_t position_ = 0;
    std::string token_;
    bool overflow_ = false;
};

}  // namespace

bool isProblemMetadataKey(const std::string& key) {
    return key.rfind("x-", 0) == 0 || key == "name" || key == "description" || key == "comment";
}

Problem problemFromJson(const json& j) {
    if (!j.is_object()) wrongType("", "a JSON object (a missionplan.problem/1 document)", j);
    checkSchema(j, kProblemSchema);
    checkKeys(j);

    const json* sitesJ = find(j, "sites");
    if (!sitesJ) throw InputError("sites", "missing (an array of site names)");
    std::vector<std::string> sites = names(*sitesJ, "sites");
    const std::size_t n = sites.size();
    checkSiteCount(n);  // before reading n x n costs

    const json* startCostsJ = find(j, "start_costs");
    const json* costsJ = find(j, "costs");
    const json* startJ = find(j, "start");
    const json* coordsJ = find(j, "coordinates");
    const bool matrix = startCostsJ || costsJ;
    const bool coords = startJ || coordsJ;
    if (matrix && coords) {
        const std::string a = startCostsJ ? "start_costs" : "costs";
        const std::string b = startJ ? "start" : "coordinates";
        throw InputError(b, "cannot be combined with " + inQuotes(a) +
                                ": give either \"start_costs\" and \"costs\", or \"start\" and \"coordinates\"");
    }
    if (!matrix && !coords)
        throw InputError("costs",
                         "missing: give either \"start_costs\" and \"costs\", or \"start\" and \"coordinates\"");

    const json* missionJ = find(j, "mission");
    const json* avoidJ = find(j, "avoid");
    std::vector<std::string> avoid = avoidJ ? names(*avoidJ, "avoid") : std::vector<std::string>{};

    auto readMission = [&]() {
        if (!missionJ) throw InputError("mission", "missing (a mission formula string)");
        if (!missionJ->is_string()) wrongType("mission", "a mission formula (string)", *missionJ);
        return missionJ->get<std::string>();
    };

    if (coords) {
        if (!startJ) throw InputError("start", "missing (\"coordinates\" needs \"start\": [x, y])");
        if (!coordsJ) throw InputError("coordinates", "missing (\"start\" needs \"coordinates\": [[x, y], ...])");
        const std::array<double, 2> start = point(*startJ, "start");
        array(*coordsJ, "coordinates", "an array of points [x, y]");
        if (coordsJ->size() != n)
            throw InputError("coordinates", "expected " + std::to_string(n) + " points (one per site), got " +
                                                std::to_string(coordsJ->size()));
        std::vector<std::array<double, 2>> points;
        points.reserve(n);
        for (std::size_t i = 0; i < n; ++i) points.push_back(point((*coordsJ)[i], idx("coordinates", i)));
        return Problem::fromCoordinates(std::move(sites), start, std::move(points), readMission(), std::move(avoid));
    }

    if (!startCostsJ) throw InputError("start_costs", "missing (\"costs\" needs \"start_costs\", one per site)");
    if (!costsJ) throw InputError("costs", "missing (\"start_costs\" needs \"costs\", an n x n matrix)");
    array(*startCostsJ, "start_costs", "an array of numbers (one per site)");
    if (startCostsJ->size() != n)
        throw InputError("start_costs", "expected " + std::to_string(n) + " entries (one per site), got " +
                                            std::to_string(startCostsJ->size()));
    std::vector<double> startCosts;
    startCosts.reserve(n);
    for (std::size_t i = 0; i < n; ++i) startCosts.push_back(cost((*startCostsJ)[i], "start_costs", i));

    array(*costsJ, "costs", "an array of rows (an n x n matrix)");
    if (costsJ->size() != n)
        throw InputError(
            "costs", "expected " + std::to_string(n) + " rows (one per site), got " + std::to_string(costsJ->size()));
    std::vector<std::vector<double>> costs(n);
    for (std::size_t i = 0; i < n; ++i) {
        const json& row = (*costsJ)[i];
        const std::string rowField = idx("costs", i);
        array(row, rowField, "a row of " + std::to_string(n) + " numbers");
        if (row.size() != n)
            throw InputError(rowField, "expected " + std::to_string(n) + " entries, got " + std::to_string(row.size()));
        costs[i].reserve(n);
        for (std::size_t k = 0; k < n; ++k) costs[i].push_back(cost(row[k], rowField, k));
    }
    return Problem(std::move(sites), std::move(startCosts), std::move(costs), readMission(), std::move(avoid));
}

namespace {

// A scenario (docs/scenarios.md) given where a problem JSON belongs: not
// JSON (no '{' first) and named *.mission or with a 'mission' or 'site' line.
bool looksLikeScenario(const std::string& path, const std::string& text) {
    std::size_t i = 0;
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i < text.size() && (text[i] == '{' || text[i] == '[')) return false;
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".mission") return true;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::size_t b = pos;
        while (b < end && (text[b] == ' ' || text[b] == '\t')) ++b;
        std::string word;
        while (b < end && std::isalpha(static_cast<unsigned char>(text[b])))
            word += static_cast<char>(std::tolower(static_cast<unsigned char>(text[b++])));
        if ((word == "mission" || word == "site") && b < end && (text[b] == ' ' || text[b] == ':' || text[b] == '\t'))
            return true;
        pos = end + 1;
    }
    return false;
}

}  // namespace

json parseProblemText(const std::string& text, const std::string& path) {
    if (looksLikeScenario(path, text))
        throw InputError("",
                         "this is a scenario file (sites on a map and a mission), not a problem JSON: plan it "
                         "with 'missionplan plan " +
                             path +
                             "' (solve reads missionplan.problem/1 JSON files; "
                             "'missionplan export " +
                             path + "' writes one from the scenario)");
    json j;
    LocatingParser parser(j);
    json::sax_parse(text, &parser);
    if (parser.structural) throw InputError("", parser.reason);
    if (parser.failed) {
        const auto [line, column] = lineColumn(text, parser.offset(text));
        throw InputError("",
                         "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + parser.reason);
    }
    return j;
}

Problem readProblemFile(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a directory, not a problem file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, std::string("cannot open file: ") + std::strerror(errno));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(path, std::string("cannot read file: ") + std::strerror(errno));
    try {
        return problemFromJson(parseProblemText(text, path));
    } catch (const InputError& e) {
        throw InputError(e.field().empty() ? path : path + ": " + e.field(), e.reason());
    }
}

ordered_json problemToJson(const Problem& p) {
    ordered_json o;
    o["schema"] = kProblemSchema;
    o["sites"] = p.sites();
    if (p.start()) {
        o["start"] = *p.start();
        o["coordinates"] = p.coordinates();
    } else {
        const CostMatrix& c = p.costs();
        const int n = c.numSites();
        o["start_costs"] = c.startCosts();
        ordered_json rows = ordered_json::array();
        for (int a = 0; a < n; ++a) {
            ordered_json row = ordered_json::array();
            for (int b = 0; b < n; ++b) row.push_back(c.at(a, b));
            rows.push_back(std::move(row));
        }
        o["costs"] = std::move(rows);
    }
    o["mission"] = p.missionText();
    o["avoid"] = p.avoidNames();
    return o;
}

}  // namespace missionplan
