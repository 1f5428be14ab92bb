#include "app/sweep.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "core/output.hpp"
#include "scene/job_files.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"

namespace sedrans::app {

namespace fs = std::filesystem;

namespace {

const char* kSweepUsage =
    "usage: sedrans sweep SCENE.toml --vary section.key=v1,v2,... [--vary ...] [--set section.key=value ...]\n"
    "                     --out DIR [--sedrans PATH]\n"
    "  every combination of the --vary lists (their cartesian product) is one run; sweep checks\n"
    "  them all, runs nothing and writes into DIR:\n"
    "    commands.txt     one `sedrans run` per line (run from this folder), each into its own folder\n"
    "                     DIR/runs/NNN_key_value...\n"
    "                     (the GNU parallel job file: parallel < DIR/commands.txt)\n"
    "    run_parallel.sh  GNU parallel, a run per core (./run_parallel.sh -j N); rerun it to continue\n"
    "    slurm.sbatch     a Slurm array job, a task per line: sbatch DIR/slurm.sbatch\n"
    "    runs.tsv         run number, folder and the varied values\n"
    "  then `sedrans collect DIR` merges the runs' summaries into DIR/results.tsv.\n"
    "  --sedrans PATH    the executable the command lines call (default: this one, "
    "by its absolute path)\n";

const char* kCollectUsage =
    "usage: sedrans collect DIR [--out FILE] [--columns key,key,...]\n"
    "  merges the summary.json of every run of the sweep in DIR (DIR/runs.tsv, written by\n"
    "  sedrans sweep) into one tab-separated table, default DIR/results.tsv: a row per run with\n"
    "  its varied values, its status (complete, incomplete, missing, unreadable) and every\n"
    "  scalar of its summary (empty where a run has none)\n"
    "  --columns q_sat,q_sat_err,...  only these summary keys, in this order\n";

int usage_error(const std::string& cmd, const std::string& msg, const char* usage) {
  std::cerr << "sedrans " << cmd << ": " << msg << "\n" << usage;
  return 1;
}

// The exit codes of main for the errors these commands raise.
template <class F>
int guarded(F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    std::cerr << "sedrans: error: " << e.what() << "\n";
    return 2;
  } catch (const IoError& e) {
    std::cerr << "sedrans: file-system failure: " << e.what() << "\n";
    return 4;
  }
}

struct Vary {
  std::string key;  // section.key
  std::vector<std::string> values;
};

// Characters kept in a run's folder name; the others become '_'.
std::string folder_word(const std::string& s) {
  std::string w;
  for (char c : s) w += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+') ? c : '_';
  return w;
}

std::string pad(std::size_t i, std::size_t width) {
  std::string s = std::to_string(i);
  return std::string(width > s.size() ? width - s.size() : 0, '0') + s;
}

std::vector<std::string> split_tab(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  for (char c : line) {
    if (c == '\t') {
      f.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  f.push_back(cur);
  return f;
}

}  // namespace

int sweep_command(const std::vector<std::string>& args, const char* argv0) {
  const std::string cmd = "sweep";
  std::string scene_path, out_dir, binary;
  std::vector<std::string> sets;
  std::vector<Vary> vary;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << kSweepUsage;
      return 0;
    }
    std::string opt = a, val;
    bool has_val = false;
    if (const auto eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      opt = a.substr(0, eq);
      val = a.substr(eq + 1);
      has_val = true;
    }
    if (opt == "--vary" || opt == "--set" || opt == "--out" || opt == "--sedrans") {
      if (!has_val) {
        if (i + 1 >= args.size()) return usage_error(cmd, opt + " needs a value", kSweepUsage);
        val = args[++i];
      }
      if (opt == "--out") out_dir = val;
      else if (opt == "--sedrans") binary = val;
      else if (opt == "--set") sets.push_back(val);
      else {
        const auto eq = val.find('=');
        const auto dot = val.find('.');
        if (eq == std::string::npos || dot == std::string::npos || dot > eq || eq + 1 >= val.size())
          return usage_error(cmd, "--vary " + val + ": expected section.key=v1,v2,... e.g. --vary transport.theta=0.2,0.3",
                             kSweepUsage);
        Vary v;
        v.key = val.substr(0, eq);
        std::string list = val.substr(eq + 1), cur;
        std::istringstream in(list);
        while (std::getline(in, cur, ','))
          if (!cur.empty()) v.values.push_back(cur);
        if (v.values.empty()) return usage_error(cmd, "--vary " + val + ": no values", kSweepUsage);
        for (std::size_t k = 0; k < v.values.size(); ++k)
          if (std::find(v.values.begin(), v.values.begin() + static_cast<long>(k), v.values[k]) !=
              v.values.begin() + static_cast<long>(k))
            return usage_error(cmd, "--vary " + v.key + ": value " + v.values[k] + " is listed twice", kSweepUsage);
        for (const auto& o : vary)
          if (o.key == v.key) return usage_error(cmd, "--vary " + v.key + " is given twice: list all its values in one --vary", kSweepUsage);
        vary.push_back(std::move(v));
      }
    } else if (!a.empty() && a[0] == '-') {
      return usage_error(cmd, "unknown option '" + a + "'", kSweepUsage);
    } else if (scene_path.empty()) {
      scene_path = a;
    } else {
      return usage_error(cmd, "more than one scene file given", kSweepUsage);
    }
  }
  if (scene_path.empty()) return usage_error(cmd, "needs a scene file", kSweepUsage);
  if (vary.empty()) return usage_error(cmd, "needs at least one --vary section.key=v1,v2,...", kSweepUsage);
  if (out_dir.empty()) return usage_error(cmd, "needs --out DIR (the folder of the job files and of the runs)", kSweepUsage);
  for (const auto& s : sets)
    for (const auto& v : vary)
      if (s.rfind(v.key + "=", 0) == 0)
        return usage_error(cmd, "--set " + s + " and --vary " + v.key + " name the same key: keep one", kSweepUsage);

  return guarded([&] {
    std::size_t n = 1;
    for (const auto& v : vary) {
      n *= v.values.size();
      if (n > 100000) throw InputError("the --vary lists make more than 100000 runs; split the sweep");
    }
    std::error_code ec;
    const fs::path dir = fs::absolute(out_dir, ec).lexically_normal();
    const std::string scene_abs = fs::absolute(scene_path, ec).lexically_normal().string();
    const std::string exe = binary.empty() ? scene::self_executable(argv0) : fs::absolute(binary, ec).string();
    const std::size_t width = std::max<std::size_t>(3, std::to_string(n).size());
    const std::string cwd = fs::current_path().string();

    // Every run checked before anything is written; the same problem in many
    // runs is reported once with the runs it concerns.
    std::map<std::string, std::vector<std::size_t>> refused;
    std::vector<std::string> commands, message_order;
    std::string manifest = "run\tdir";
    for (const auto& v : vary) manifest += "\t" + v.key;
    manifest += "\n";
    int cpus = 1;
    std::vector<std::size_t> digit(vary.size(), 0);  // odometer: the first --vary turns slowest
    for (std::size_t r = 1; r <= n; ++r) {
      std::vector<std::string> run_sets = sets;
      std::string name = pad(r, width), row;
      for (std::size_t k = 0; k < vary.size(); ++k) {
        const std::string& val = vary[k].values[digit[k]];
        run_sets.push_back(vary[k].key + "=" + val);
        name += "_" + folder_word(vary[k].key.substr(vary[k].key.rfind('.') + 1)) + "_" + folder_word(val);
        row += "\t" + val;
      }
      const fs::path run_dir = fs::path("runs") / name;
      try {
        const auto sc = scene::load_scene(scene_path, run_sets);
        scene::check_scene(sc);
        if (sc.has("transport")) cpus = std::max(cpus, static_cast<int>(sc.integer("transport", "threads")));
      } catch (const InputError& e) {
        std::string m = e.what();
        if (!refused.count(m)) message_order.push_back(m);
        refused[m].push_back(r);
      }
      // from the folder sweep ran in: a path inside the scene or a --set value
      // (static_bed.profile_file) means there what it meant when checked here
      commands.push_back("cd " + scene::shell_quote(cwd) + " && " + scene::run_command(exe, scene_abs, dir / run_dir, run_sets));
      manifest += std::to_string(r) + "\t" + run_dir.string() + row + "\n";
      for (std::size_t k = vary.size(); k-- > 0;) {
        if (++digit[k] < vary[k].values.size()) break;
        digit[k] = 0;
      }
    }
    if (!refused.empty()) {
      std::size_t bad = 0;
      for (const auto& [m, runs] : refused) bad += runs.size();
      std::string msg = std::to_string(bad) + " of the " + std::to_string(n) + " runs of the sweep are refused; nothing was written:";
      for (const auto& m : message_order) {
        const auto& runs = refused[m];
        std::string which = runs.size() == n ? "every run" : "run";
        if (runs.size() != n)
          for (std::size_t k = 0; k < runs.size() && k < 8; ++k) which += (k ? ", " : " ") + std::to_string(runs[k]);
        if (runs.size() != n && runs.size() > 8) which += ", ...";
        msg += "\n" + which + ": " + m;
      }
      throw InputError(msg);
    }
    // A folder holding another sweep is not mixed with this one.
    if (fs::exists(dir / "runs.tsv")) {
      const std::string old = core::read_file(dir / "runs.tsv");
      if (old != manifest)
        throw InputError(out_dir + " holds another sweep (its runs.tsv lists other runs): choose another --out, or remove " +
                         out_dir);
    }
    scene::JobFiles jobs;
    jobs.dir = dir;
    jobs.commands = commands;
    jobs.job_name = "sedrans-" + folder_word(fs::path(scene_path).stem().string());
    jobs.cpus_per_task = cpus;
    std::string what;
    for (const auto& v : vary) what += (what.empty() ? "" : " x ") + v.key + " (" + std::to_string(v.values.size()) + ")";
    jobs.description = "sedrans sweep of " + scene_abs + ": " + std::to_string(n) + " runs, " + what;
    scene::write_job_files(jobs);
    core::write_file_atomic(dir / "runs.tsv", manifest);
    std::cout << "sedrans sweep: " << n << " runs of " << scene_path << " (" << what << ") written into " << out_dir
              << ":\n"
              << "  GNU parallel:  " << (dir / "run_parallel.sh").string() << "   (or: parallel < "
              << (dir / "commands.txt").string() << ")\n"
              << "  Slurm:         sbatch " << (dir / "slurm.sbatch").string() << "\n"
              << "  then:          sedrans collect " << out_dir << "\n";
    return 0;
  });
}

// ---- collect ---------------------------------------------------------------

namespace {

// The scalars of a JSON object as table cells: numbers as written, strings
// unescaped (tabs and line breaks as spaces), true/false, null as an empty
// cell. Nested objects and arrays are skipped (the table holds scalars).
class FlatJson {
 public:
  explicit FlatJson(const std::string& text) : t_(text) {}
  std::vector<std::pair<std::string, std::string>> parse() {
    std::vector<std::pair<std::string, std::string>> out;
    ws();
    expect('{');
    ws();
    if (peek() == '}') return out;
    for (;;) {
      ws();
      std::string key = string();
      ws();
      expect(':');
      ws();
      bool scalar = true;
      std::string cell = value(scalar);
      if (scalar) out.emplace_back(std::move(key), std::move(cell));
      ws();
      if (peek() == ',') {
        ++i_;
        continue;
      }
      expect('}');
      return out;
    }
  }

 private:
  const std::string& t_;
  std::size_t i_ = 0;
  char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("not valid JSON at byte " + std::to_string(i_) + ": " + what);
  }
  void ws() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\t' || t_[i_] == '\r')) ++i_;
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  static void utf8(std::string& s, unsigned cp) {
    if (cp < 0x80) {
      s += static_cast<char>(cp);
    } else if (cp < 0x800) {
      s += static_cast<char>(0xc0 | (cp >> 6));
      s += static_cast<char>(0x80 | (cp & 0x3f));
    } else {
      s += static_cast<char>(0xe0 | (cp >> 12));
      s += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
      s += static_cast<char>(0x80 | (cp & 0x3f));
    }
  }
  std::string string() {
    expect('"');
    std::string s;
    while (peek() != '"') {
      if (i_ >= t_.size()) fail("unterminated string");
      char c = t_[i_++];
      if (c != '\\') {
        s += c;
        continue;
      }
      if (i_ >= t_.size()) fail("unterminated escape");
      const char e = t_[i_++];
      switch (e) {
        case 'n': case 't': case 'r': s += ' '; break;
        case 'b': case 'f': break;
        case 'u': {
          if (i_ + 4 > t_.size() || !std::all_of(t_.begin() + static_cast<long>(i_), t_.begin() + static_cast<long>(i_ + 4),
                                                 [](char h) { return std::isxdigit(static_cast<unsigned char>(h)) != 0; }))
            fail("bad \\u escape");
          utf8(s, static_cast<unsigned>(std::stoul(t_.substr(i_, 4), nullptr, 16)));
          i_ += 4;
          break;
        }
        default: s += e;  // \" \\ \/
      }
    }
    ++i_;
    return s;
  }
  std::string value(bool& scalar) {
    const char c = peek();
    if (c == '"') {
      std::string s = string();
      std::replace(s.begin(), s.end(), '\t', ' ');
      return s;
    }
    if (c == '{' || c == '[') {
      scalar = false;
      skip_nested();
      return "";
    }
    const std::size_t b = i_;
    while (i_ < t_.size() && std::string(",}] \n\t\r").find(t_[i_]) == std::string::npos) ++i_;
    std::string w = t_.substr(b, i_ - b);
    if (w.empty()) fail("expected a value");
    return w == "null" ? std::string() : w;
  }
  void skip_nested() {
    int depth = 0;
    do {
      const char c = peek();
      if (c == '\0') fail("unterminated object or array");
      if (c == '"') {
        string();
        continue;
      }
      if (c == '{' || c == '[') ++depth;
      if (c == '}' || c == ']') --depth;
      ++i_;
    } while (depth > 0);
  }
};

}  // namespace

int collect_command(const std::vector<std::string>& args) {
  const std::string cmd = "collect";
  std::string dir_arg, out_arg, columns_arg;
  bool select = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << kCollectUsage;
      return 0;
    }
    const auto eq = a.find('=');
    const std::string opt = a.rfind("--", 0) == 0 && eq != std::string::npos ? a.substr(0, eq) : a;
    if (opt == "--out" || opt == "--columns") {
      std::string v;
      if (opt == a) {
        if (i + 1 >= args.size()) return usage_error(cmd, opt + " needs a value", kCollectUsage);
        v = args[++i];
      } else {
        v = a.substr(eq + 1);
      }
      if (opt == "--out") out_arg = v;
      else {
        columns_arg = v;
        select = true;
      }
    } else if (!a.empty() && a[0] == '-') {
      return usage_error(cmd, "unknown option '" + a + "'", kCollectUsage);
    } else if (dir_arg.empty()) {
      dir_arg = a;
    } else {
      return usage_error(cmd, "more than one folder given", kCollectUsage);
    }
  }
  if (dir_arg.empty()) return usage_error(cmd, "needs the folder of a sweep (the --out of sedrans sweep)", kCollectUsage);

  return guarded([&] {
    const fs::path dir = dir_arg;
    const fs::path manifest = dir / "runs.tsv";
    if (!fs::exists(manifest))
      throw InputError(manifest.string() + " is missing: " + dir_arg +
                       " is not the folder of a sweep (sedrans sweep SCENE --vary ... --out " + dir_arg + " writes it)");
    std::istringstream in(core::read_file(manifest));
    std::string line;
    std::getline(in, line);
    const auto head = split_tab(line);
    if (head.size() < 3 || head[0] != "run" || head[1] != "dir")
      throw InputError(manifest.string() + ": not a sweep's run list (expected the header run, dir, varied keys)");
    const std::vector<std::string> keys(head.begin() + 2, head.end());

    struct Row {
      std::vector<std::string> fields;  // run, dir, varied values
      std::string status;
      std::map<std::string, std::string> cells;
    };
    std::vector<Row> rows;
    std::vector<std::string> columns;  // summary keys, in the order first seen
    std::set<std::string> seen;
    std::map<std::string, int> count;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      Row r;
      r.fields = split_tab(line);
      if (r.fields.size() != head.size())
        throw InputError(manifest.string() + ": the row '" + line + "' has " + std::to_string(r.fields.size()) +
                         " fields, the header " + std::to_string(head.size()));
      const fs::path summary = dir / r.fields[1] / "summary.json";
      if (!fs::exists(summary)) {
        r.status = fs::exists(dir / r.fields[1] / "checkpoint.bin") ? "incomplete" : "missing";
      } else {
        try {
          for (auto& [k, v] : FlatJson(core::read_file(summary)).parse()) {
            if (seen.insert(k).second) columns.push_back(k);
            r.cells[k] = v;
          }
          const auto c = r.cells.find("complete");
          r.status = c != r.cells.end() && c->second == "false" ? "incomplete" : "complete";
        } catch (const InputError& e) {
          r.status = "unreadable";
          std::cerr << "sedrans collect: " << summary.string() << ": " << e.what() << "\n";
        }
      }
      ++count[r.status];
      rows.push_back(std::move(r));
    }
    if (select) {  // only the named summary keys, in the order named
      std::vector<std::string> chosen;
      std::istringstream names(columns_arg);
      for (std::string k; std::getline(names, k, ',');) {
        if (k.empty()) continue;
        if (!seen.count(k)) std::cerr << "sedrans collect: no run's summary has the key '" << k << "' (an empty column)\n";
        chosen.push_back(k);
      }
      columns = chosen;
    }
    std::string table = "run\tdir";
    for (const auto& k : keys) table += "\t" + k;
    table += "\tstatus";
    for (const auto& c : columns) table += "\t" + c;
    table += "\n";
    for (const auto& r : rows) {
      for (std::size_t k = 0; k < r.fields.size(); ++k) table += (k ? "\t" : "") + r.fields[k];
      table += "\t" + r.status;
      for (const auto& c : columns) {
        const auto it = r.cells.find(c);
        table += "\t" + (it == r.cells.end() ? std::string() : it->second);
      }
      table += "\n";
    }
    const fs::path out = out_arg.empty() ? dir / "results.tsv" : fs::path(out_arg);
    core::write_file_atomic(out, table);
    std::string tally;
    for (const char* s : {"complete", "incomplete", "missing", "unreadable"})
      if (count[s]) tally += (tally.empty() ? "" : ", ") + std::to_string(count[s]) + " " + s;
    std::cerr << "sedrans collect: " << rows.size() << " runs (" << (tally.empty() ? "none" : tally) << ") into "
              << out.string() << "\n";
    return 0;
  });
}

}  // namespace sedrans::app
