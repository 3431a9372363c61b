#pragma once
// The mission language: infix task formulas to postfix programs
// (shunting-yard, the paper's Algorithm 1). See docs/semantics.md.

#include <string>
#include <vector>

#include "mission/Mission.h"

namespace missionplan {

/// Compiles `text` into a Mission over `siteNames`.
///
/// Grammar (spec): atoms `<>a`, `F a`, `◇a` or bare `a`; `!` `~` `not` `¬`;
/// `&` `and` `∧`; `|` `or` `∨`; parentheses; `atleast(k, e1, ..., em)`;
/// tasks separated by `;` or `then`, or the paper's nested form
/// `<>((phi_1) & <>((phi_2) & <>(phi_3)))`.
///
/// Words and keywords (keywords are lower case; site names are case sensitive):
/// - After an eventually marker (`<>`, `◇`, or `F` used as one) the next word
///   is always a site name, so every site is reachable: `<>F`, `<>and`, `<>not`.
/// - `F` means eventually when a site name or `(` follows it (a word other
///   than `and`, `or`, `then`); otherwise it is the site `F` (`F & A`, `F and A`).
/// - `atleast` is the k-of-m operator only when `(` follows; else a site name.
/// - `not` is always negation where an operand is expected; `and`, `or`,
///   `then` are always operators, so as bare operands they are errors.
/// - `&&` and `||` are accepted for `&` and `|`; U+00A0 counts as a space.
///
/// Missions: `;`/`then` separate segments; each segment is read in the nested
/// form: a `<>(...)` that is a conjunct of the task's group (through any chain
/// of `&`, parenthesised or not) is cut out and opens the next task; a group
/// that is a whole `<>(...)` is just its inside (so `<>(A | B)` is one task).
/// Task text is the segment as written, or, for a task from the nested form,
/// its formula without the group's parentheses and without the cut-out part.
///
/// Spellings from temporal logic (spec): `->` `=>` `implies` and `<->` `<=>`
/// `iff` inside a task (looser than `|`; `->` right associative, `<->` not
/// chaining); `G !a`, `[] !a`, `always not a`, `G (!a & !b)` add the sites to
/// the mission's avoid list (after `avoid`, without duplicates) when they are
/// an item of their own or a conjunct of the first task, else an error; `U`,
/// `R`, `W`, `M`, `X` and `G` on anything else are errors that name the
/// operator and say what to write. A task of `->` or `<->` that is true with
/// nothing visited draws a warning (`MAIL -> KITCHEN` is not "then").
/// Each task records its column and its atoms' columns (Task::column).
///
/// Limits: 1 MiB of text, nesting (parentheses and atleast) 1000 deep, 10000
/// tasks, 20 warnings (plus a count of the rest). Parsing is iterative.
///
/// Throws SyntaxError (column and what was expected; an unknown site with the
/// closest known name) and InputError. Warnings (mixed `&`/`|` at one level
/// without parentheses) are stored in the Mission.
Mission compileMission(const std::string& text, const std::vector<std::string>& siteNames,
                       const std::vector<int>& avoid = {});

}  // namespace missionplan
