// fuzz_driver: a mutation fuzzer for the case reader, --set overrides and the CSV import, for
// machines without libFuzzer (and for CTest: a fixed, seeded budget). It mutates the seed files
// (cases/, tests/regression/bad/) byte- and token-wise, runs each input as `ryushi check` would
// (fuzz_input.hpp), and stops at the first finding: an exception that is not a ryushi::Error
// (abort), a crash or a sanitizer report (the process dies), or an input that runs longer than
// --timeout seconds (SIGALRM ends the process). The input being run is always in OUT/last_input,
// so a finding can be replayed: fuzz_driver --replay OUT/last_input.
//
//   fuzz_driver --base DIR --out DIR [--runs N] [--seed S] [--timeout S] SEED_FILE...
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_input.hpp"

namespace fs = std::filesystem;
using ryushi::fuzz::Target;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::vector<std::string> interesting_numbers = {
    "0", "-1", "1", "0.0", "-0.0", "1e300", "-1e300", "1e-300", "nan", "inf", "-inf", "2147483648", "-2147483649",
    "9223372036854775807", "-9223372036854775808", "1e6", "3e9", "1e-9", "4294967296", "0.5", "1000", "1e308"};
const std::vector<std::string> interesting_strings = {
    "\"\"", "\"../x\"", "\"/tmp/x\"", "\".\"", "\"" + std::string(300, 'n') + "\"", "\"a b\"", "\"\\u0000\"",
    "[]", "[1.0]", "[1.0, 2.0, 3.0, 4.0]", "{}", "true", "\"1 mm\"", "\"1 kg\"", "\"nan m\"", "\"1e400 m\""};

struct Mutator {
  std::mt19937_64 rng;
  std::size_t pick(std::size_t n) { return n ? std::uniform_int_distribution<std::size_t>(0, n - 1)(rng) : 0; }

  void mutate(std::string& s, const std::vector<std::string>& others) {
    // Half the inputs get one mutation (most often a token: the file stays valid TOML and the
    // reader's and solvers' checks are reached), the others up to four.
    const int count = pick(2) ? 1 : 1 + static_cast<int>(pick(4));
    for (int k = 0; k < count; ++k) {
      switch (pick(10)) {
        case 0:  // one byte
          if (!s.empty()) s[pick(s.size())] = static_cast<char>(pick(256));
          break;
        case 1: {  // delete a span
          if (s.empty()) break;
          const auto at = pick(s.size());
          s.erase(at, 1 + pick(std::min<std::size_t>(64, s.size() - at)));
          break;
        }
        case 2: {  // duplicate a span
          if (s.empty()) break;
          const auto at = pick(s.size());
          const auto n = 1 + pick(std::min<std::size_t>(128, s.size() - at));
          s.insert(pick(s.size() + 1), s.substr(at, n));
          break;
        }
        case 3:
        case 4:
        case 8: replace_token(s, true); break;
        case 5:
        case 9: replace_token(s, false); break;
        case 6: {  // a line of another seed
          if (others.empty()) break;
          const std::string& o = others[pick(others.size())];
          const auto lines = split_lines(o);
          if (lines.empty()) break;
          const auto pos = line_start(s, pick(split_lines(s).size() + 1));
          s.insert(pos, lines[pick(lines.size())] + "\n");
          break;
        }
        default: {  // swap two lines
          auto lines = split_lines(s);
          if (lines.size() < 2) break;
          std::swap(lines[pick(lines.size())], lines[pick(lines.size())]);
          s.clear();
          for (const auto& l : lines) s += l + "\n";
        }
      }
    }
  }

  /// A number (digits, sign, dot, exponent) or a quoted string replaced by an interesting one.
  void replace_token(std::string& s, bool number) {
    std::vector<std::pair<std::size_t, std::size_t>> tokens;
    for (std::size_t i = 0; i < s.size();) {
      if (number && (std::isdigit(static_cast<unsigned char>(s[i])) != 0)) {
        std::size_t j = i;
        while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.' || s[j] == 'e' ||
                                s[j] == 'E' || s[j] == '-' || s[j] == '+'))
          ++j;
        tokens.emplace_back(i, j - i);
        i = j;
      } else if (!number && s[i] == '"') {
        const auto j = s.find('"', i + 1);
        if (j == std::string::npos) break;
        tokens.emplace_back(i, j - i + 1);
        i = j + 1;
      } else {
        ++i;
      }
    }
    if (tokens.empty()) return;
    const auto [at, n] = tokens[pick(tokens.size())];
    const auto& pool = number ? interesting_numbers : interesting_strings;
    s.replace(at, n, pool[pick(pool.size())]);
  }

  static std::vector<std::string> split_lines(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  static std::size_t line_start(const std::string& s, std::size_t line) {
    std::size_t at = 0;
    for (std::size_t k = 0; k < line && at < s.size(); ++k) {
      const auto nl = s.find('\n', at);
      if (nl == std::string::npos) return s.size();
      at = nl + 1;
    }
    return at;
  }
};

/// "section.key" of the `key = value` lines of a case text, for override mutations.
std::vector<std::string> keys_of(const std::string& text) {
  std::vector<std::string> keys;
  std::string section;
  for (const auto& line : Mutator::split_lines(text)) {
    if (line.size() > 2 && line.front() == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const auto eq = line.find(" = ");
    if (eq == std::string::npos || line.front() == '#' || line.front() == ' ') continue;
    keys.push_back((section.empty() ? "" : section + ".") + line.substr(0, eq));
  }
  return keys;
}

int usage() {
  std::fprintf(stderr, "usage: fuzz_driver --base DIR --out DIR [--runs N] [--seed S] [--timeout S] SEED...\n"
                       "       fuzz_driver --base DIR --replay FILE\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string base = ".", out_dir = ".", replay;
  long runs = 1000;
  unsigned long seed = 1;
  unsigned timeout = 60;
  std::vector<fs::path> seeds;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--base") base = value();
    else if (a == "--out") out_dir = value();
    else if (a == "--runs") runs = std::atol(value().c_str());
    else if (a == "--seed") seed = std::strtoul(value().c_str(), nullptr, 10);
    else if (a == "--timeout") timeout = static_cast<unsigned>(std::atoi(value().c_str()));
    else if (a == "--replay") replay = value();
    else if (!a.empty() && a[0] == '-') return usage();
    else seeds.emplace_back(a);
  }
  if (!replay.empty()) {
    const std::string input = read_file(replay);
    ryushi::fuzz::run_input(reinterpret_cast<const std::uint8_t*>(input.data()), input.size(), base);
    std::printf("replayed %s: no finding\n", replay.c_str());
    return 0;
  }
  if (seeds.empty()) return usage();
  fs::create_directories(out_dir);
  const fs::path last = fs::path(out_dir) / "last_input";

  // The seeds: case texts (for the case and override targets) and CSV files.
  std::vector<std::string> cases, case_paths, csvs;
  for (const auto& p : seeds) {
    const std::string text = read_file(p);
    if (p.extension() == ".csv") {
      csvs.push_back(text);
    } else {
      cases.push_back(text);
      case_paths.push_back(fs::relative(fs::absolute(p), fs::absolute(base)).string());
    }
  }
  Mutator m{std::mt19937_64(seed)};
  long counts[3] = {0, 0, 0};
  long accepted = 0;
  const auto start = std::chrono::steady_clock::now();
  for (long r = 0; r < runs; ++r) {
    auto target = static_cast<Target>(m.pick(3));
    if (target == Target::csv && csvs.empty()) target = Target::case_text;
    if (cases.empty()) target = Target::csv;
    std::string input(1, static_cast<char>(target));
    if (target == Target::case_text) {
      std::string text = cases[m.pick(cases.size())];
      m.mutate(text, cases);
      input += text;
    } else if (target == Target::overrides) {
      const auto k = m.pick(cases.size());
      input += case_paths[k];
      const auto keys = keys_of(cases[k]);
      const int count = 1 + static_cast<int>(m.pick(3));
      for (int j = 0; j < count && !keys.empty(); ++j) {
        std::string value = m.pick(2) ? interesting_numbers[m.pick(interesting_numbers.size())]
                                      : interesting_strings[m.pick(interesting_strings.size())];
        std::string key = keys[m.pick(keys.size())];
        if (m.pick(8) == 0) m.mutate(key, {});
        input += "\n" + key + "=" + value;
      }
    } else {
      std::string text = csvs[m.pick(csvs.size())];
      m.mutate(text, csvs);
      input += text;
    }
    ++counts[static_cast<int>(target)];
    {
      std::ofstream f(last, std::ios::binary | std::ios::trunc);
      f.write(input.data(), static_cast<std::streamsize>(input.size()));
    }
    alarm(timeout);  // a hang ends the process (SIGALRM), last_input names it
    accepted += ryushi::fuzz::run_input(reinterpret_cast<const std::uint8_t*>(input.data()), input.size(), base) ==
                ryushi::fuzz::Outcome::accepted;
    alarm(0);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("fuzz: %ld inputs in %.1f s (case %ld, overrides %ld, csv %ld; %ld accepted, %ld rejected with an "
              "error), seed %lu: no finding\n", runs, seconds, counts[0], counts[1], counts[2], accepted, runs - accepted,
              seed);
  return 0;
}
