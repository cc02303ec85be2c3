// The fluid solver's input vocabulary (fluid_solver/README.md, "Input
// vocabulary"): `keyword value...` tokens, from an input file or from the
// arguments of the LIGGGHTS fix ibm/fluid. One parser and one table of
// keywords for both, so the words and their checks are the same everywhere.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "core/config.hpp"

namespace gibm {

// A keyword that a caller adds to the vocabulary (the LIGGGHTS fluid fix's
// own: every, frozen, ...), read by the same parser with the same rules and
// messages: one value, checked as `kind` says, then handed to `apply` (which
// may throw InputError for a rule of its own); or a word of the vocabulary
// that the caller refuses (kind Refused, with the reason). It replaces an
// entry of the vocabulary of the same name.
struct KeywordSpec {
  enum class Kind { Count, Choice, Word, Refused };
  std::string name;
  Kind kind = Kind::Word;
  std::string usage;                  // "every N"
  long min = 1;                       // Count: a whole number in [min, 2^31 - 1]
  std::vector<std::string> choices;   // Choice: the words allowed
  std::string reason;                 // Refused: why the word is not used here
  std::function<void(const std::string& value)> apply;  // Count, Choice, Word
};

// Parses keyword/value tokens in order into a SolverConfig (defaults from
// config.hpp for what is not given) and validates it (validate_solver_config).
// Throws InputError naming the keyword, the value and the rule broken.
// `extra`: keywords of the caller's, parsed among the others (KeywordSpec).
// `given`, when not null, receives the names of the keywords that were read,
// so a caller can tell a default from a value given equal to it.
SolverConfig parse_solver_config(const std::vector<std::string>& tokens, const std::vector<KeywordSpec>& extra = {},
                                 std::set<std::string>* given = nullptr);

// Reads an input file: one `keyword value...` per line, `#` starts a comment,
// blank lines are skipped. The tokens of all lines are parsed as one list, as
// by parse_solver_config; errors also name the file and line.
SolverConfig read_solver_input(const std::string& path);

// The rules between keywords (a periodic direction has no wall velocity, the
// stretched band lies inside the box, ...). parse_solver_config calls it; a
// caller that edits a SolverConfig afterwards calls it again.
void validate_solver_config(const SolverConfig& config);

// The vocabulary as the Markdown table of fluid_solver/README.md ("Input
// vocabulary"), from the same entries the parser reads (fluid_solver --vocabulary).
std::string vocabulary_markdown();

}  // namespace gibm
