#include "mission/Lexer.h"

#include <cstdio>

#include "common/Error.h"

namespace missionplan::language {

namespace {

bool isWordStart(unsigned char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool isWordChar(unsigned char c) { return isWordStart(c) || (c >= '0' && c <= '9'); }
bool isDigit(unsigned char c) { return c >= '0' && c <= '9'; }

// Decodes one UTF-8 code point at s[i]; returns its length, or 0 when the
// bytes are not well-formed UTF-8 (overlong forms and surrogates included).
std::size_t decodeUtf8(const std::string& s, std::size_t i, char32_t& cp) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    std::size_t len;
    char32_t min;
    if (b0 < 0x80) {
        cp = b0;
        return 1;
    } else if ((b0 & 0xE0) == 0xC0) {
        len = 2, cp = b0 & 0x1F, min = 0x80;
    } else if ((b0 & 0xF0) == 0xE0) {
        len = 3, cp = b0 & 0x0F, min = 0x800;
    } else if ((b0 & 0xF8) == 0xF0) {
        len = 4, cp = b0 & 0x07, min = 0x10000;
    } else {
        return 0;
    }
    if (i + len > s.size()) return 0;
    for (std::size_t k = 1; k < len; ++k) {
        const auto b = static_cast<unsigned char>(s[i + k]);
        if ((b & 0xC0) != 0x80) return 0;
        cp = (cp << 6) | (b & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
    return len;
}

std::string codePointName(char32_t cp) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "U+%04X", static_cast<unsigned>(cp));
    return buf;
}

}  // namespace

std::vector<Token> tokenize(const std::string& text) {
    std::vector<Token> out;
    std::size_t i = 0;
    int col = 1;
    const std::size_t n = text.size();
    auto push = [&](Tok kind, std::size_t len, int cols) {
        out.push_back({kind, i, i + len, col});
        i += len;
        col += cols;
    };
    while (i < n) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
            ++i, ++col;
        } else if (isWordStart(c)) {
            std::size_t j = i;
            while (j < n && isWordChar(static_cast<unsigned char>(text[j]))) ++j;
            push(Tok::Word, j - i, static_cast<int>(j - i));
        } else if (isDigit(c)) {
            std::size_t j = i;
            while (j < n && isDigit(static_cast<unsigned char>(text[j]))) ++j;
            if (j < n && isWordChar(static_cast<unsigned char>(text[j]))) {
                std::size_t e = j;
                while (e < n && isWordChar(static_cast<unsigned char>(text[e]))) ++e;
                throw SyntaxError(col, "site names start with a letter or '_', not a digit: " +
                                           quoted(std::string_view(text).substr(i, e - i)));
            }
            push(Tok::Number, j - i, static_cast<int>(j - i));
        } else if (c == '<') {
            if (i + 1 < n && text[i + 1] == '>') {
                push(Tok::Diamond, 2, 2);
            } else if (i + 2 < n && (text[i + 1] == '-' || text[i + 1] == '=') && text[i + 2] == '>') {
                push(Tok::Iff, 3, 3);
            } else {
                throw SyntaxError(col, "expected '<>' (eventually) or '<->' (if and only if), found a lone '<'");
            }
        } else if ((c == '-' || c == '=') && i + 1 < n && text[i + 1] == '>') {
            push(Tok::Implies, 2, 2);
        } else if (c == '-' || c == '=') {
            throw SyntaxError(col, "unexpected character '" + std::string(1, static_cast<char>(c)) +
                                       "' in the mission (implication is written '->'; tasks in order are "
                                       "separated by ';')");
        } else if (c == '[') {
            if (i + 1 < n && text[i + 1] == ']') {
                push(Tok::Box, 2, 2);
            } else {
                throw SyntaxError(col,
                                  "unexpected character '[' in the mission ('[]' is 'always', accepted only "
                                  "as in '[] !WET': avoid WET for the whole mission)");
            }
        } else if (c == ']') {
            throw SyntaxError(col, "unexpected character ']' in the mission");
        } else if (c == '&') {
            push(Tok::And, (i + 1 < n && text[i + 1] == '&') ? 2 : 1, (i + 1 < n && text[i + 1] == '&') ? 2 : 1);
        } else if (c == '|') {
            push(Tok::Or, (i + 1 < n && text[i + 1] == '|') ? 2 : 1, (i + 1 < n && text[i + 1] == '|') ? 2 : 1);
        } else if (c == '!' || c == '~') {
            push(Tok::Not, 1, 1);
        } else if (c == ';') {
            push(Tok::Semi, 1, 1);
        } else if (c == '(') {
            push(Tok::LParen, 1, 1);
        } else if (c == ')') {
            push(Tok::RParen, 1, 1);
        } else if (c == ',') {
            push(Tok::Comma, 1, 1);
        } else if (c >= 0x80) {
            char32_t cp = 0;
            const std::size_t len = decodeUtf8(text, i, cp);
            if (len == 0) throw SyntaxError(col, "the text is not valid UTF-8 here");
            switch (cp) {
                case 0x25C7:
                    push(Tok::Diamond, len, 1);
                    break;  // ◇
                case 0x00AC:
                    push(Tok::Not, len, 1);
                    break;  // ¬
                case 0x2227:
                    push(Tok::And, len, 1);
                    break;  // ∧
                case 0x2228:
                    push(Tok::Or, len, 1);
                    break;  // ∨
                case 0x00A0:
                    i += len, ++col;
                    break;    // no-break space, as pasted from documents
                case 0x2192:  // → ⇒ ⟶ ⟹
                case 0x21D2:
                case 0x27F6:
                case 0x27F9:
                    throw SyntaxError(col, "unexpected character '" + text.substr(i, len) + "' (" + codePointName(cp) +
                                               ") in the mission: implication is written '->' (and tasks in order "
                                               "are separated by ';')");
                case 0x2194:  // ↔ ⇔ ⟷ ⟺
                case 0x21D4:
                case 0x27F7:
                case 0x27FA:
                    throw SyntaxError(col, "unexpected character '" + text.substr(i, len) + "' (" + codePointName(cp) +
                                               ") in the mission: 'if and only if' is written '<->'");
                case 0x25A1:  // □ ◻
                case 0x25FB:
                    throw SyntaxError(col, "unexpected character '" + text.substr(i, len) + "' (" + codePointName(cp) +
                                               ") in the mission: 'always' is written '[]' or 'G', as in '[] !WET'");
                default:
                    throw SyntaxError(col, "unexpected character '" + text.substr(i, len) + "' (" + codePointName(cp) +
                                               ") in the mission");
            }
        } else if (c < 0x20 || c == 0x7F) {
            throw SyntaxError(col, "unexpected control character " + codePointName(c) + " in the mission");
        } else {
            throw SyntaxError(col,
                              "unexpected character '" + std::string(1, static_cast<char>(c)) + "' in the mission");
        }
    }
    out.push_back({Tok::End, n, n, col});
    return out;
}

std::string quoted(std::string_view s) {
    constexpr std::size_t kMax = 40;
    if (s.size() <= kMax) return "'" + std::string(s) + "'";
    // Cut on a code-point boundary so the message stays valid UTF-8.
    std::size_t cut = kMax;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    return "'" + std::string(s.substr(0, cut)) + "...'";
}

std::string describeToken(const std::string& text, const Token& t) {
    if (t.kind == Tok::End) return "the end of the text";
    return quoted(tokenText(text, t));
}

}  // namespace missionplan::language
