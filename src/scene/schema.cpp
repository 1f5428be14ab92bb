#include "scene/schema.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstdint>
#include <limits>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <toml.hpp>

#include "core/errors.hpp"
#include "core/output.hpp"
#include "scene/physical.hpp"

namespace sedrans::scene {

std::vector<Problem> cross_checks(const Scene& scene);  // sections.cpp

namespace {

using TomlValue = toml::basic_value<toml::discard_comments, std::map, std::vector>;

// An echo of user text in a message: at most 80 bytes, then the length.
std::string clip(const std::string& s) {
  constexpr std::size_t keep = 80;
  if (s.size() <= keep) return s;
  std::size_t n = keep;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xc0) == 0x80) --n;  // (not inside a UTF-8 sequence)
  return s.substr(0, n) + "... (" + std::to_string(s.size()) + " bytes)";
}

// An integer literal (TOML: decimal with optional sign and underscores, or
// 0x / 0o / 0b) whose value does not fit a 64-bit signed integer: toml11
// 3.7 reads it without a word as the nearest limit.
bool integer_overflows(std::string lit) {
  while (!lit.empty() && (lit.back() == ' ' || lit.back() == '\t')) lit.pop_back();
  while (!lit.empty() && (lit.front() == ' ' || lit.front() == '\t')) lit.erase(0, 1);
  std::string digits;
  bool neg = false;
  std::size_t i = 0;
  if (i < lit.size() && (lit[i] == '+' || lit[i] == '-')) neg = lit[i++] == '-';
  int base = 10;
  if (lit.size() > i + 1 && lit[i] == '0' && (lit[i + 1] == 'x' || lit[i + 1] == 'o' || lit[i + 1] == 'b')) {
    base = lit[i + 1] == 'x' ? 16 : lit[i + 1] == 'o' ? 8 : 2;
    i += 2;
  }
  for (; i < lit.size(); ++i) {
    const char c = lit[i];
    if (c == '_') continue;
    const bool ok = base == 16 ? std::isxdigit(static_cast<unsigned char>(c)) != 0 : (c >= '0' && c < '0' + std::min(base, 10));
    if (!ok) return false;  // (not an integer literal)
    digits += c;
  }
  if (digits.empty()) return false;
  errno = 0;
  const std::string text = (neg ? "-" : "") + digits;
  (void)std::strtoll(text.c_str(), nullptr, base);
  return errno == ERANGE;
}

std::string where_of(const TomlValue& v, const std::string& fallback) {
  const auto loc = v.location();
  if (loc.line() == 0) return fallback;
  return loc.file_name() + ":" + std::to_string(loc.line()) + ":" + std::to_string(loc.column());
}

std::string type_name(KeyType t) {
  switch (t) {
    case KeyType::Real: return "a real number";
    case KeyType::Integer: return "an integer";
    case KeyType::String: return "a string";
    case KeyType::Boolean: return "true or false";
  }
  return "?";
}

std::string range_text(const KeySpec& k) {
  if (k.type == KeyType::String) {
    if (k.choices.empty()) return "any string";
    std::string s = "one of";
    for (const auto& c : k.choices) s += " \"" + c + "\"";
    return s;
  }
  if (k.type == KeyType::Boolean) return "true or false";
  std::ostringstream os;
  const bool lo = k.min > -1e307, hi = k.max < 1e307;
  if (lo && hi)
    os << (k.min_open ? "(" : "[") << core::format_double(k.min) << ", " << core::format_double(k.max)
       << (k.max_open ? ")" : "]");
  else if (lo)
    os << (k.min_open ? "> " : ">= ") << core::format_double(k.min);
  else if (hi)
    os << (k.max_open ? "< " : "<= ") << core::format_double(k.max);
  else
    os << "any finite value";
  return k.automatic ? "-1 (automatic) or " + os.str() : os.str();
}

std::string suggest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = 1000;
  for (const auto& c : candidates) {
    const std::size_t dist = edit_distance(word, c);
    if (dist < best_d) { best_d = dist; best = c; }
  }
  if (!best.empty() && best_d <= std::max<std::size_t>(2, word.size() / 3)) return "; did you mean '" + best + "'?";
  return "";
}

std::string literal_of(const TomlValue& v) {
  std::ostringstream os;
  os << v;
  std::string s = os.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// Convert one TOML value to a checked Value; appends problems.
std::optional<Value> convert(const KeySpec& k, const TomlValue& v, const std::string& section,
                             const std::string& where, std::vector<Problem>& problems) {
  const std::string key = section + "." + k.name;
  Value out;
  out.type = k.type;
  out.origin = where;
  auto fail = [&](const std::string& msg) {
    problems.push_back({where, key, literal_of(v), msg});
    return std::nullopt;
  };
  switch (k.type) {
    case KeyType::Real: {
      double x;
      if (v.is_floating()) x = v.as_floating();
      else if (v.is_integer()) x = static_cast<double>(v.as_integer());
      else return fail("wrong type: expected " + type_name(k.type) + " in " + k.unit + ", allowed " + range_text(k));
      if (!std::isfinite(x))
        return fail("not a finite number; allowed " + range_text(k) + (k.default_value.empty() ? "" : " (default " + k.default_value + ")"));
      out.real = x;
      break;
    }
    case KeyType::Integer: {
      if (!v.is_integer()) return fail("wrong type: expected " + type_name(k.type) + ", allowed " + range_text(k));
      out.integer = v.as_integer();
      if (out.integer == std::numeric_limits<std::int64_t>::max() || out.integer == std::numeric_limits<std::int64_t>::min()) {
        // (toml11 reads a literal beyond the range as the limit: look at the text)
        const std::string line = v.location().line_str();
        const auto eq = line.find('=');
        std::string lit = eq == std::string::npos ? line : line.substr(eq + 1);
        if (const auto hash = lit.find('#'); hash != std::string::npos) lit.resize(hash);
        if (integer_overflows(lit)) {
          problems.push_back({where, key, clip(lit), "integer out of the 64-bit range; allowed " + range_text(k)});
          return std::nullopt;
        }
      }
      out.real = static_cast<double>(out.integer);
      break;
    }
    case KeyType::String: {
      if (!v.is_string()) return fail("wrong type: expected " + type_name(k.type) + ", allowed " + range_text(k));
      out.str = v.as_string().str;
      if (!k.choices.empty() && std::find(k.choices.begin(), k.choices.end(), out.str) == k.choices.end())
        return fail("not an allowed value; allowed " + range_text(k) + suggest(out.str, k.choices));
      return out;
    }
    case KeyType::Boolean: {
      if (!v.is_boolean()) return fail("wrong type: expected true or false");
      out.boolean = v.as_boolean();
      return out;
    }
  }
  const double x = out.real;
  if (k.automatic && x == -1.0) return out;
  const bool below = k.min_open ? !(x > k.min) : !(x >= k.min);
  const bool above = k.max_open ? !(x < k.max) : !(x <= k.max);
  if (below || above)
    return fail("out of range: allowed " + range_text(k) + " [" + k.unit + "]; " + k.doc +
                (k.default_value.empty() ? "" : " (default " + k.default_value + ")"));
  return out;
}

TomlValue parse_default(const KeySpec& k) {
  std::istringstream is("v = " + k.default_value);
  auto t = toml::parse<toml::discard_comments, std::map, std::vector>(is, "default");
  return t.at("v");
}

}  // namespace

const KeySpec* SectionSpec::find(const std::string& key) const {
  for (const auto& k : keys)
    if (k.name == key) return &k;
  return nullptr;
}

const SectionSpec* find_section(const std::string& name) {
  for (const auto& s : section_specs())
    if (s.name == name) return &s;
  return nullptr;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string Value::literal() const {
  switch (type) {
    case KeyType::Real: {
      std::string s = core::format_double(real);
      if (s.find_first_of(".eE") == std::string::npos) s += ".0";
      return s;
    }
    case KeyType::Integer: return std::to_string(integer);
    case KeyType::Boolean: return boolean ? "true" : "false";
    case KeyType::String: return "\"" + core::json_escape(str) + "\"";
  }
  return "";
}

std::string Problem::to_string() const {
  std::string s = clip(where) + ": ";
  if (!key.empty()) s += "'" + clip(key) + "'";
  if (!value.empty()) s += " = " + clip(value);
  if (!key.empty() || !value.empty()) s += ": ";
  return s + message;
}

namespace {
const Value& get(const Scene& s, const std::string& section, const std::string& key) {
  auto it = s.sections.find(section);
  if (it == s.sections.end()) throw InputError("scene has no section [" + section + "]");
  auto jt = it->second.find(key);
  if (jt == it->second.end()) throw InputError("scene section [" + section + "] has no key '" + key + "'");
  return jt->second;
}
}  // namespace

double Scene::real(const std::string& s, const std::string& k) const { return get(*this, s, k).real; }
long long Scene::integer(const std::string& s, const std::string& k) const { return get(*this, s, k).integer; }
const std::string& Scene::str(const std::string& s, const std::string& k) const { return get(*this, s, k).str; }
bool Scene::boolean(const std::string& s, const std::string& k) const { return get(*this, s, k).boolean; }

std::string Scene::kind() const {
  for (const auto& spec : section_specs())
    if (spec.is_scene_kind && has(spec.name)) return spec.name;
  return "";
}

std::string Scene::to_toml() const {
  std::ostringstream os;
  // (the path escaped: a newline in it would end the comment)
  os << "# resolved scene (defaults filled in) from " << core::json_escape(source) << "\n";
  for (const auto& spec : section_specs()) {
    auto it = sections.find(spec.name);
    if (it == sections.end()) continue;
    os << "\n[" << spec.name << "]\n";
    for (const auto& k : spec.keys) {
      auto jt = it->second.find(k.name);
      if (jt == it->second.end()) continue;
      // a derived value ([physical]) and a contact form key at its default
      // (KeySpec::form_key) are written as comments: the scene reloads as given
      const bool as_comment = jt->second.derived || (k.form_key && jt->second.origin == "default");
      os << (as_comment ? "# " : "") << k.name << " = " << jt->second.literal() << "  # [" << k.unit << "] "
         << (jt->second.derived ? "" : "from ") << jt->second.origin << "\n";
    }
    if (auto nt = notes.find(spec.name); nt != notes.end())
      for (const auto& line : nt->second) os << "# " << line << "\n";
  }
  return os.str();
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a folder, not a scene file; give the path of a .toml file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the scene file (missing or unreadable); check the path");
  std::stringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the scene file");
  return load_scene_text(buf.str(), path, overrides);
}

namespace {
// TOML files are UTF-8 without control characters other than tab, LF and CR
// (TOML 1.0, "Spec"). Checked before parsing: it gives a precise message, and
// it keeps such bytes away from toml11 3.7, which the fuzzer caught reading
// past its buffer on a NUL after an unterminated literal string.
void check_encoding(const std::string& text, const std::string& path) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    auto where = [&] { return path + ":" + std::to_string(line) + ":" + std::to_string(col); };
    if (c == '\n') {
      ++line;
      col = 1;
      ++i;
      continue;
    }
    if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      throw InputError(where() + ": control character " + hex + " is not allowed in a TOML file; remove it (is this a text file?)");
    }
    // Well-formed UTF-8 (utf8_sequence_length). The same rule as toml11's
    // own check, whose failure path reads past its buffer (toml11 3.7.1,
    // parse_literal_string resets a location with another buffer's
    // iterator; the fuzzer found it with a literal string holding F6 8F 97 91).
    const std::size_t len = utf8_sequence_length(text, i);
    if (len == 0) throw InputError(where() + ": invalid UTF-8 byte sequence; TOML files must be UTF-8 text");
    i += len;
    ++col;
  }
}

}  // namespace

std::size_t utf8_sequence_length(const std::string& text, std::size_t i) {
  if (i >= text.size()) return 0;
  const unsigned char c = static_cast<unsigned char>(text[i]);
  std::size_t len = 0;
  unsigned char lo = 0x80, hi = 0xbf;  // range of the second byte (Unicode Table 3-7)
  if (c < 0x80) len = 1;
  else if (c >= 0xc2 && c <= 0xdf) len = 2;
  else if (c >= 0xe0 && c <= 0xef) { len = 3; if (c == 0xe0) lo = 0xa0; if (c == 0xed) hi = 0x9f; }
  else if (c >= 0xf0 && c <= 0xf4) { len = 4; if (c == 0xf0) lo = 0x90; if (c == 0xf4) hi = 0x8f; }
  bool ok = len > 0 && i + len <= text.size();
  for (std::size_t k = 1; ok && k < len; ++k) {
    const unsigned char b = static_cast<unsigned char>(text[i + k]);
    ok = k == 1 ? (b >= lo && b <= hi) : (b >> 6) == 0x2;
  }
  return ok ? len : 0;
}

Scene load_scene_text(const std::string& text, const std::string& path, const std::vector<std::string>& overrides) {
  check_encoding(text, path);
  for (const auto& o : overrides) {
    check_encoding(o, "--set");
    // one line each: TOML would read text after a newline as a new key, or drop it
    for (char c : o)
      if (static_cast<unsigned char>(c) < 0x20)
        throw InputError("--set " + clip(o) + ": a control character (byte " + std::to_string(static_cast<unsigned char>(c)) +
                         ", e.g. a newline) in the value; give one key and one value per --set");
  }
  TomlValue root;
  try {
    std::istringstream is(text);
    root = toml::parse<toml::discard_comments, std::map, std::vector>(is, path);
  } catch (const toml::syntax_error& e) {
    const auto& loc = e.location();
    throw InputError(path + ":" + std::to_string(loc.line()) + ":" + std::to_string(loc.column()) +
                     ": TOML syntax error; fix the line shown:\n" + e.what());
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot parse the scene file: " + e.what());
  }

  std::vector<Problem> problems;
  // Overrides: section.key=value, parsed as TOML literals so types follow the same rules.
  std::map<std::string, std::map<std::string, TomlValue>> set_values;
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    const auto dot = o.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
      problems.push_back({"--set", o, "", "expected --set section.key=value, e.g. --set static_bed.Re_star=100"});
      continue;
    }
    const std::string section = o.substr(0, dot), key = o.substr(dot + 1, eq - dot - 1), lit = o.substr(eq + 1);
    if (set_values.count(section) && set_values[section].count(key)) {
      problems.push_back({"--set", section + "." + key, clip(lit), "given twice; give each key once"});
      continue;
    }
    if (integer_overflows(lit)) {
      problems.push_back({"--set", section + "." + key, clip(lit), "integer out of the 64-bit range; give a smaller value"});
      continue;
    }
    try {
      std::istringstream is("v = " + lit);
      auto t = toml::parse<toml::discard_comments, std::map, std::vector>(is, "--set");
      set_values[section][key] = t.at("v");
    } catch (const std::exception&) {
      try {  // a bare word is taken as a string
        std::istringstream is("v = \"" + lit + "\"");
        auto t = toml::parse<toml::discard_comments, std::map, std::vector>(is, "--set");
        set_values[section][key] = t.at("v");
      } catch (const std::exception&) {
        problems.push_back({"--set", section + "." + key, clip(lit), "cannot read this value as TOML"});
      }
    }
  }

  Scene scene;
  scene.source = path;
  if (!root.is_table()) throw InputError(path + ": the scene file is not a TOML table");
  std::vector<std::string> section_names;
  for (const auto& s : section_specs()) section_names.push_back(s.name);

  auto visit_section = [&](const std::string& name, const TomlValue* table, const std::map<std::string, TomlValue>* sets) {
    const SectionSpec* spec = find_section(name);
    const std::string where = table ? where_of(*table, path) : (sets ? std::string("--set") : std::string("default"));
    if (!spec) {
      problems.push_back({where, "[" + name + "]", "", "unknown section" + suggest(name, section_names) +
                                                           "; known sections: " + [&] {
                                                             std::string s;
                                                             for (const auto& n : section_names) s += (s.empty() ? "" : ", ") + n;
                                                             return s;
                                                           }()});
      return;
    }
    auto& resolved = scene.sections[name];
    std::vector<std::string> key_names;
    for (const auto& k : spec->keys) key_names.push_back(k.name);
    auto check_unknown = [&](const std::string& key, const std::string& w, const std::string& lit) {
      if (spec->find(key)) return false;
      problems.push_back({w, name + "." + key, lit, "unknown key in [" + name + "]" + suggest(key, key_names) +
                                                        " (see `sedrans keys` for every key)"});
      return true;
    };
    if (table) {
      if (!table->is_table()) {
        problems.push_back({where, name, literal_of(*table), "expected a section [" + name + "], found a value"});
        return;
      }
      for (const auto& [key, v] : table->as_table()) {
        if (check_unknown(key, where_of(v, where), literal_of(v))) continue;
        if (auto val = convert(*spec->find(key), v, name, where_of(v, where), problems)) resolved[key] = *val;
      }
    }
    if (sets) {
      for (const auto& [key, v] : *sets) {
        if (check_unknown(key, "--set", literal_of(v))) continue;
        if (auto val = convert(*spec->find(key), v, name, "--set", problems)) resolved[key] = *val;
      }
    }
    for (const auto& k : spec->keys) {
      if (resolved.count(k.name)) continue;
      if (k.default_value.empty()) {
        problems.push_back({where, name + "." + k.name, "", "required key is missing: " + k.doc + "; allowed " + range_text(k)});
        continue;
      }
      std::vector<Problem> ignore;
      if (auto val = convert(k, parse_default(k), name, "default", ignore)) resolved[k.name] = *val;
    }
  };

  for (const auto& [name, table] : root.as_table()) {
    auto it = set_values.find(name);
    visit_section(name, &table, it == set_values.end() ? nullptr : &it->second);
  }
  for (const auto& [name, sets] : set_values)
    if (!root.as_table().count(name)) visit_section(name, nullptr, &sets);

  int kinds = 0;
  std::string kind_names;
  for (const auto& s : section_specs())
    if (s.is_scene_kind) {
      kind_names += (kind_names.empty() ? "" : ", ") + ("[" + s.name + "]");
      if (scene.has(s.name)) ++kinds;
    }
  if (kinds != 1)
    problems.push_back({path, "", "", (kinds == 0 ? std::string("the scene names nothing to run") : std::string("the scene names more than one thing to run")) +
                                          ": give exactly one of " + kind_names});

  // Option sections: filled with defaults when the scene kind reads them,
  // refused when it does not (a scene builds only what it names).
  if (kinds == 1) {
    const SectionSpec* kind = find_section(scene.kind());
    for (const auto& s : section_specs()) {
      if (s.is_scene_kind) continue;
      const bool used = std::find(kind->uses.begin(), kind->uses.end(), s.name) != kind->uses.end();
      const bool optional =
          std::find(kind->optional_uses.begin(), kind->optional_uses.end(), s.name) != kind->optional_uses.end();
      if (used && !scene.has(s.name)) visit_section(s.name, nullptr, nullptr);
      if (!used && !optional && scene.has(s.name))
        problems.push_back({path, "[" + s.name + "]", "", "section not used by a [" + kind->name + "] scene; remove it"});
    }
  }
  if (problems.empty()) problems = apply_physical(scene);
  if (problems.empty()) {
    auto more = cross_checks(scene);
    problems.insert(problems.end(), more.begin(), more.end());
  }
  if (!problems.empty()) {
    // Report in file order (line number after the first ':'), --set and defaults last.
    auto line_of = [](const Problem& p) {
      const auto a = p.where.find(':');
      if (a == std::string::npos) return 1L << 30;
      try {
        return std::stol(p.where.substr(a + 1));
      } catch (const std::exception&) {
        return 1L << 30;
      }
    };
    std::stable_sort(problems.begin(), problems.end(), [&](const Problem& x, const Problem& y) { return line_of(x) < line_of(y); });
    std::string msg = path + ": " + std::to_string(problems.size()) + " problem" + (problems.size() > 1 ? "s" : "") +
                      " in the scene; nothing was run or written:";
    for (const auto& p : problems) msg += "\n  " + p.to_string();
    throw InputError(msg);
  }
  return scene;
}

std::string reference_markdown() {
  std::ostringstream os;
  for (const auto& s : section_specs()) {
    os << "### [" << s.name << "]" << (s.is_scene_kind ? " (scene kind)" : "") << "\n\n" << s.doc << "\n\n";
    os << "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
    for (const auto& k : s.keys)
      os << "| `" << k.name << "` | " << type_name(k.type) << " | " << k.unit << " | "
         << (k.default_value.empty() ? "required" : "`" + k.default_value + "`") << " | " << range_text(k) << " | " << k.doc << " |\n";
    os << "\n";
  }
  return os.str();
}

}  // namespace sedrans::scene
