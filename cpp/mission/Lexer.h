#pragma once
// Tokens of the mission language (see Compiler.h and docs/semantics.md).
// Internal to the compiler; not part of the public API.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace missionplan::language {

enum class Tok : std::uint8_t {
    Word,     // [A-Za-z_][A-Za-z0-9_]*: a site name or a keyword, decided by the parser from context
    Number,   // [0-9]+: only the count k of atleast(k, ...)
    Diamond,  // "<>" or U+25C7: "eventually"
    Not,      // "!" "~" U+00AC (the word "not" is a Word)
    And,      // "&" "&&" U+2227 (the word "and" is a Word)
    Or,       // "|" "||" U+2228 (the word "or" is a Word)
    Semi,     // ";" (the word "then" is a Word)
    LParen,
    RParen,
    Comma,
    Box,      // "[]": "always" (spec: Spellings from temporal logic); the word "always" is a Word
    Implies,  // "->" "=>" (the word "implies" is a Word)
    Iff,      // "<->" "<=>" (the word "iff" is a Word)
    End,      // end of the text; always the last token
};

struct Token {
    Tok kind;
    std::size_t begin;  // byte offsets into the mission text
    std::size_t end;
    int column;  // 1-based code-point column of the first character
};

/// Splits `text` into tokens ending with Tok::End. Throws SyntaxError (with
/// the column) for invalid UTF-8 and characters outside the language.
std::vector<Token> tokenize(const std::string& text);

/// The token's source text.
inline std::string_view tokenText(const std::string& text, const Token& t) {
    return std::string_view(text).substr(t.begin, t.end - t.begin);
}

/// `s` in quotes, shortened when very long (for messages).
std::string quoted(std::string_view s);

/// How a token reads in a message: "'&'", "'R2'", "the end of the text".
std::string describeToken(const std::string& text, const Token& t);

}  // namespace missionplan::language
