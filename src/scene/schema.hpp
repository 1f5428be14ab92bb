#pragma once
// Scene files: TOML, one section per component. A section present builds its
// component; an absent one is never built. Every key has a type, a unit, a
// default, an allowed range and a line of documentation, kept in one static
// table (sections.cpp) that also generates the scene-file reference.
//
// Input is converted once, here, at the boundary: the rest of sedrans sees
// plain numbers in the paper's dimensionless units.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sedrans::scene {

enum class KeyType { Real, Integer, String, Boolean };

struct KeySpec {
  std::string name;
  KeyType type = KeyType::Real;
  std::string unit;              // "d", "sqrt(d/g)", "-", ...
  std::string doc;
  std::string default_value;     // as TOML literal; empty = required
  double min = -1e308, max = 1e308;
  bool min_open = false, max_open = false;  // strict bounds ("> 1" rather than ">= 1")
  std::vector<std::string> choices;         // for strings
  // -1 is allowed besides [min, max] and means "automatic" (the doc says
  // what it becomes); any other value outside the range is refused.
  bool automatic = false;
  // One of alternative forms of the same input (contact: k and gamma, or the
  // targets): while at its default it is written to the resolved scene as a
  // comment, so that the resolved scene reloads as the same form.
  bool form_key = false;
  // false for a key added after checkpoints were written whose default
  // leaves the run unchanged: at its default it stays out of the scene hash
  // (scene_hash), so that those checkpoints still resume.
  bool hashed_at_default = true;
};

struct SectionSpec {
  std::string name;
  std::string doc;
  bool is_scene_kind = false;  // one of these must be present: it decides what runs
  std::vector<KeySpec> keys;
  std::vector<std::string> uses;  // for a scene kind: the option sections it reads (filled with defaults when absent)
  std::vector<std::string> optional_uses;  // for a scene kind: option sections it accepts, built only when present
  const KeySpec* find(const std::string& key) const;
};

const std::vector<SectionSpec>& section_specs();
const SectionSpec* find_section(const std::string& name);

// One resolved value with where it came from.
struct Value {
  KeyType type = KeyType::Real;
  double real = 0;
  long long integer = 0;
  bool boolean = false;
  std::string str;
  std::string origin;  // "file.toml:12", "default", "--set"
  // Derived from other keys (the dimensionless values of a [physical]
  // section): shown in the resolved scene as a comment, so that reading the
  // resolved scene back derives it again instead of clashing with its source.
  bool derived = false;
  std::string literal() const;  // TOML literal, for the resolved scene
};

// A problem found in the input: everything needed to fix it.
struct Problem {
  std::string where;   // file:line:column or "--set"
  std::string key;     // section.key (may be empty for syntax errors)
  std::string value;   // offending value as written
  std::string message; // what is wrong, allowed range, the fix
  std::string to_string() const;
};

class Scene {
 public:
  std::string source;                                      // the file path
  std::map<std::string, std::map<std::string, Value>> sections;  // resolved, defaults filled
  std::map<std::string, std::vector<std::string>> notes;          // comment lines after a section in to_toml

  bool has(const std::string& section) const { return sections.count(section) != 0; }
  double real(const std::string& section, const std::string& key) const;
  long long integer(const std::string& section, const std::string& key) const;
  const std::string& str(const std::string& section, const std::string& key) const;
  bool boolean(const std::string& section, const std::string& key) const;
  std::string kind() const;   // the scene-kind section present
  std::string to_toml() const;  // resolved scene, with origins as comments
};

// Parse and validate. Collects all problems of the file (and of the --set
// overrides) and throws one InputError listing them; nothing is written.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
// Same, from text already read; `path` names it in messages (and resolves profile files).
Scene load_scene_text(const std::string& text, const std::string& path, const std::vector<std::string>& overrides = {});

// Markdown reference of every section and key (README, `sedrans keys`).
std::string reference_markdown();

// The length of the well-formed UTF-8 sequence (RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF) starting at s[i]; 0 where
// there is none.
std::size_t utf8_sequence_length(const std::string& s, std::size_t i);

// Edit distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace sedrans::scene
