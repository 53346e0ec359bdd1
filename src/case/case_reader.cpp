// Reading and validating case files (TOML).
//
// Every key of the schema is described once, in case_keys(): its dotted name,
// the kind of value, the allowed range or words, and where it goes in
// CaseConfig. Reading, the unknown-key check, suggestions and error texts all
// work from that one table.
#include "case/case_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>
#include <variant>

#include <toml++/toml.h>

namespace eisph {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------
// Allowed ranges of numeric keys.

// An interval of the real line, each end open or closed, optionally with 0
// taken out.
struct Interval {
  double low = -infinity;
  double high = infinity;
  bool low_closed = false;
  bool high_closed = false;
  bool zero_excluded = false;

  static Interval above(double low) { return {low, infinity, false, false, false}; }
  static Interval at_least(double low) { return {low, infinity, true, false, false}; }
  static Interval open(double low, double high) { return {low, high, false, false, false}; }
  static Interval closed(double low, double high) { return {low, high, true, true, false}; }
  static Interval left_open(double low, double high) { return {low, high, false, true, false}; }
  static Interval nonzero() { return {-infinity, infinity, false, false, true}; }

  bool contains(double x) const {
    const bool above_low = low_closed ? x >= low : x > low;
    const bool below_high = high_closed ? x <= high : x < high;
    return above_low && below_high && !(zero_excluded && x == 0.0);
  }

  // "> 0", ">= 4", "in (0, 1]", "!= 0"
  std::string describe() const {
    const bool bounded_below = std::isfinite(low);
    const bool bounded_above = std::isfinite(high);
    if (bounded_below && bounded_above) {
      return fmt::format("in {}{}, {}{}", low_closed ? '[' : '(', low, high, high_closed ? ']' : ')');
    }
    if (bounded_below) return fmt::format("{} {}", low_closed ? ">=" : ">", low);
    if (bounded_above) return fmt::format("{} {}", high_closed ? "<=" : "<", high);
    return zero_excluded ? "!= 0" : "any number";
  }
};

// ---------------------------------------------------------------------------
// Key descriptors.

enum class ValueKind { real, integer, word, text };

struct WordIndex {
  std::size_t index;
};

// A value that has passed its key's checks, ready to be stored.
using CheckedValue = std::variant<double, int, WordIndex, std::string>;

struct KeyDescriptor {
  std::string_view name;  // dotted: "fluid.nu"
  ValueKind kind;
  Interval range;                       // real and integer keys
  std::vector<std::string_view> words;  // word keys
  std::string allowed;                  // "a number > 0", "one of "wall", "lid""
  std::function<void(CaseConfig&, const CheckedValue&)> store;

  std::string_view section() const { return name.substr(0, name.find('.')); }
  std::string_view leaf() const { return name.substr(name.find('.') + 1); }
};

// The field `config.*section.*member`, as a callable.
template <class Section, class T>
auto member(Section CaseConfig::*section, T Section::*field) {
  return [section, field](CaseConfig& config) -> T& { return config.*section.*field; };
}

template <class Field>
KeyDescriptor real_key(std::string_view name, Interval range, Field field) {
  return {name, ValueKind::real, range, {}, fmt::format("a number {}", range.describe()),
          [field](CaseConfig& config, const CheckedValue& value) {
            field(config) = std::get<double>(value);
          }};
}

template <class Field>
KeyDescriptor integer_key(std::string_view name, Interval range, Field field) {
  return {name, ValueKind::integer, range, {}, fmt::format("an integer {}", range.describe()),
          [field](CaseConfig& config, const CheckedValue& value) {
            field(config) = std::get<int>(value);
          }};
}

template <class Field>
KeyDescriptor text_key(std::string_view name, Field field) {
  return {name, ValueKind::text, {}, {}, "a non-empty string",
          [field](CaseConfig& config, const CheckedValue& value) {
            field(config) = std::get<std::string>(value);
          }};
}

template <class Enum>
struct Choice {
  std::string_view word;
  Enum value;
};

template <class Enum, class Field>
KeyDescriptor word_key(std::string_view name, std::vector<Choice<Enum>> choices, Field field) {
  std::vector<std::string_view> words;
  for (const auto& choice : choices) words.push_back(choice.word);
  std::string allowed = fmt::format("one of \"{}\"", fmt::join(words, "\", \""));
  return {name, ValueKind::word, {}, std::move(words), std::move(allowed),
          [choices = std::move(choices), field](CaseConfig& config, const CheckedValue& value) {
            field(config) = choices.at(std::get<WordIndex>(value).index).value;
          }};
}

// The schema. Order here is the order of the "known keys" lists.
const std::vector<KeyDescriptor>& case_keys() {
  using C = CaseConfig;
  static const std::vector<KeyDescriptor> keys = {
      text_key("case.name", [](C& config) -> std::string& { return config.name; }),

      real_key("cavity.length", Interval::above(0), member(&C::cavity, &C::Cavity::length)),
      integer_key("cavity.n", Interval::at_least(4), member(&C::cavity, &C::Cavity::n)),
      real_key("cavity.lid_velocity", Interval::nonzero(),
               member(&C::cavity, &C::Cavity::lid_velocity)),
      integer_key("cavity.dummy_layers", Interval::closed(3, 10),
                  member(&C::cavity, &C::Cavity::dummy_layers)),
      word_key<LidCorners>("cavity.lid_corners",
                           {{"wall", LidCorners::wall}, {"lid", LidCorners::lid}},
                           member(&C::cavity, &C::Cavity::lid_corners)),

      real_key("fluid.rho", Interval::above(0), member(&C::fluid, &C::Fluid::rho)),
      real_key("fluid.nu", Interval::above(0), member(&C::fluid, &C::Fluid::nu)),

      real_key("kernel.h_over_dx", Interval::closed(1, 2), member(&C::kernel, &C::Kernel::h_over_dx)),
      real_key("kernel.eta_over_h", Interval::left_open(0, 1),
               member(&C::kernel, &C::Kernel::eta_over_h)),

      real_key("time.courant", Interval::left_open(0, 1), member(&C::time, &C::Time::courant)),
      real_key("time.end", Interval::above(0), member(&C::time, &C::Time::end)),
      real_key("time.steady_tolerance", Interval::at_least(0),
               member(&C::time, &C::Time::steady_tolerance)),

      real_key("solver.pressure_stabilisation", Interval::left_open(0, 1),
               member(&C::solver, &C::Solver::pressure_stabilisation)),
      word_key<ProjectionScheme>("solver.projection",
                                 {{"nonincremental", ProjectionScheme::nonincremental},
                                  {"stabilised", ProjectionScheme::stabilised}},
                                 member(&C::solver, &C::Solver::projection)),
      word_key<DummyVelocityRule>(
          "solver.dummy_velocity",
          {{"copy", DummyVelocityRule::copy}, {"mirror", DummyVelocityRule::mirror}},
          member(&C::solver, &C::Solver::dummy_velocity)),
      word_key<PressureSolver>("solver.pressure_solver",
                               {{"direct", PressureSolver::direct},
                                {"bicgstab", PressureSolver::bicgstab},
                                {"cg", PressureSolver::cg}},
                               member(&C::solver, &C::Solver::pressure_solver)),
      real_key("solver.tolerance", Interval::open(0, 1), member(&C::solver, &C::Solver::tolerance)),
      integer_key("solver.max_iterations", Interval::at_least(1),
                  member(&C::solver, &C::Solver::max_iterations)),

      integer_key("output.log_every", Interval::at_least(1), member(&C::output, &C::Output::log_every)),
      real_key("output.snapshot_interval", Interval::above(0),
               member(&C::output, &C::Output::snapshot_interval)),
      integer_key("output.profile_points", Interval::closed(101, 100000),
                  member(&C::output, &C::Output::profile_points)),
      real_key("output.blowup_factor", Interval::above(1),
               member(&C::output, &C::Output::blowup_factor)),
  };
  return keys;
}

const KeyDescriptor* find_key(std::string_view dotted) {
  const auto& keys = case_keys();
  const auto it = std::find_if(keys.begin(), keys.end(),
                               [&](const KeyDescriptor& key) { return key.name == dotted; });
  return it == keys.end() ? nullptr : &*it;
}

std::vector<std::string_view> section_names() {
  std::vector<std::string_view> sections;
  for (const auto& key : case_keys()) {
    if (std::find(sections.begin(), sections.end(), key.section()) == sections.end()) {
      sections.push_back(key.section());
    }
  }
  return sections;
}

bool is_section(std::string_view name) {
  const auto sections = section_names();
  return std::find(sections.begin(), sections.end(), name) != sections.end();
}

std::vector<std::string_view> leaves_of(std::string_view section) {
  std::vector<std::string_view> leaves;
  for (const auto& key : case_keys()) {
    if (key.section() == section) leaves.push_back(key.leaf());
  }
  return leaves;
}

// ---------------------------------------------------------------------------
// Suggestions for typos.

// Optimal string alignment distance: insertions, deletions, substitutions and
// transpositions of neighbours each cost 1.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// "; did you mean 'nu'?" when a candidate is within two edits, else "".
std::string suggestion(std::string_view typo, const std::vector<std::string_view>& candidates,
                       std::string_view open_quote = "'", std::string_view close_quote = "'") {
  constexpr std::size_t max_distance = 2;
  const std::string_view* best = nullptr;
  std::size_t best_distance = max_distance + 1;
  for (const auto& candidate : candidates) {
    const std::size_t distance = edit_distance(typo, candidate);
    if (distance < best_distance) {
      best = &candidate;
      best_distance = distance;
    }
  }
  return best ? fmt::format("; did you mean {}{}{}?", open_quote, *best, close_quote) : "";
}

std::string unknown_key_in_section(std::string_view dotted, std::string_view section) {
  const std::string_view leaf = dotted.substr(section.size() + 1);
  const auto leaves = leaves_of(section);
  return fmt::format("unknown key '{}' (known keys in [{}]: {}){}", dotted, section,
                     fmt::join(leaves, ", "), suggestion(leaf, leaves));
}

std::string unknown_section(std::string_view section) {
  const auto sections = section_names();
  return fmt::format("unknown section [{}] (known sections: {}){}", section,
                     fmt::join(sections, ", "), suggestion(section, sections, "[", "]"));
}

// A plain key at the top level, e.g. "nu = 0.01" before any [section].
std::string key_outside_sections(std::string_view name) {
  if (is_section(name)) {
    return fmt::format("'{}' is a section, not a key (known keys in [{}]: {})", name, name,
                       fmt::join(leaves_of(name), ", "));
  }
  const auto& keys = case_keys();
  const auto same_leaf = std::find_if(keys.begin(), keys.end(),
                                      [&](const KeyDescriptor& key) { return key.leaf() == name; });
  const std::string hint =
      same_leaf == keys.end() ? "" : fmt::format("; did you mean '{}'?", same_leaf->name);
  return fmt::format("key '{}' is outside any section (known sections: {}){}", name,
                     fmt::join(section_names(), ", "), hint);
}

// What is wrong with a name that is not in the schema. `names_a_table` is set
// when the name stands for a table in the file ([name] or name = {...}).
std::string unknown_name_message(std::string_view dotted, bool names_a_table) {
  const auto dot = dotted.find('.');
  const std::string_view section = dotted.substr(0, dot);
  if (dot != std::string_view::npos && is_section(section)) {
    return unknown_key_in_section(dotted, section);
  }
  if (dot != std::string_view::npos || names_a_table) return unknown_section(section);
  return key_outside_sections(dotted);
}

// ---------------------------------------------------------------------------
// Checking one value against its descriptor.

// Where a value came from, for error texts.
struct Origin {
  std::string where;  // "cases/x.toml:7" or "--set time.courant=1.5"
  bool echo_value;    // file errors repeat "key = value"; an override already shows it
};

std::string node_text(const toml::node& node) {
  if (node.is_table()) return "(a table)";
  if (node.is_array()) return "(an array)";
  if (const auto* text = node.as_string()) return fmt::format("{:?}", text->get());
  std::ostringstream text;
  node.visit([&](const auto& value) { text << value; });
  return text.str();
}

[[noreturn]] void reject(const KeyDescriptor& key, const toml::node& node, const Origin& origin,
                         std::string_view requirement) {
  if (origin.echo_value) {
    throw CaseError(fmt::format("{}: {} = {}: must be {}", origin.where, key.name,
                                node_text(node), requirement));
  }
  throw CaseError(fmt::format("{}: {} must be {}", origin.where, key.name, requirement));
}

double checked_real(const KeyDescriptor& key, const toml::node& node, const Origin& origin) {
  double x = 0.0;
  if (const auto* real = node.as_floating_point()) {
    x = real->get();
  } else if (const auto* integer = node.as_integer()) {
    x = static_cast<double>(integer->get());
  } else {
    reject(key, node, origin, key.allowed);
  }
  if (!std::isfinite(x)) reject(key, node, origin, "a finite number " + key.range.describe());
  if (!key.range.contains(x)) reject(key, node, origin, key.range.describe());
  return x;
}

int checked_integer(const KeyDescriptor& key, const toml::node& node, const Origin& origin) {
  const auto* integer = node.as_integer();
  if (!integer) reject(key, node, origin, key.allowed);
  const std::int64_t n = integer->get();
  if (!key.range.contains(static_cast<double>(n))) reject(key, node, origin, key.range.describe());
  if (n > std::numeric_limits<int>::max() || n < std::numeric_limits<int>::min()) {
    reject(key, node, origin,
           fmt::format("{} and at most {}", key.range.describe(), std::numeric_limits<int>::max()));
  }
  return static_cast<int>(n);
}

WordIndex checked_word(const KeyDescriptor& key, const toml::node& node, const Origin& origin) {
  const auto* text = node.as_string();
  if (!text) reject(key, node, origin, key.allowed);
  const auto found = std::find(key.words.begin(), key.words.end(), text->get());
  if (found == key.words.end()) reject(key, node, origin, key.allowed);
  return WordIndex{std::size_t(found - key.words.begin())};
}

std::string checked_text(const KeyDescriptor& key, const toml::node& node, const Origin& origin) {
  const auto* text = node.as_string();
  if (!text || text->get().empty()) reject(key, node, origin, key.allowed);
  return text->get();
}

CheckedValue checked_value(const KeyDescriptor& key, const toml::node& node, const Origin& origin) {
  switch (key.kind) {
    case ValueKind::real: return checked_real(key, node, origin);
    case ValueKind::integer: return checked_integer(key, node, origin);
    case ValueKind::word: return checked_word(key, node, origin);
    case ValueKind::text: return checked_text(key, node, origin);
  }
  throw std::logic_error("unhandled ValueKind");
}

// Checks `node` against the key called `dotted` and stores it in `config`.
void apply_setting(CaseConfig& config, std::string_view dotted, bool names_a_table,
                   const toml::node& node, const Origin& origin) {
  const KeyDescriptor* key = find_key(dotted);
  if (!key) throw CaseError(fmt::format("{}: {}", origin.where, unknown_name_message(dotted, names_a_table)));
  key->store(config, checked_value(*key, node, origin));
}

// ---------------------------------------------------------------------------
// The case file.

std::string one_line(std::string_view text) {
  std::string line(text);
  std::replace(line.begin(), line.end(), '\n', ' ');
  return line;
}

std::string read_text(const std::filesystem::path& file) {
  std::error_code status;
  if (std::filesystem::is_directory(file, status)) {
    throw CaseError(fmt::format("cannot open case file '{}': {}", file.string(),
                                std::make_error_code(std::errc::is_a_directory).message()));
  }
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const int error = errno != 0 ? errno : ENOENT;
    throw CaseError(fmt::format("cannot open case file '{}': {}", file.string(),
                                std::generic_category().message(error)));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw CaseError(fmt::format("cannot read case file '{}'", file.string()));
  }
  return text.str();
}

toml::table parse_case_file(const std::filesystem::path& file) {
  const std::string text = read_text(file);
  try {
    return toml::parse(text, file.string());
  } catch (const toml::parse_error& error) {
    const auto& begin = error.source().begin;
    throw CaseError(fmt::format("{}:{}:{}: malformed TOML: {}", file.string(), begin.line,
                                begin.column, one_line(error.description())));
  }
}

// One key = value of the file, with its place in the file.
struct FileEntry {
  std::string dotted;
  bool names_a_table;
  const toml::node* node;
  toml::source_position position;
};

// The file's entries in reading order: keys of known sections as
// "section.key", anything else at the top level as it stands (so that it is
// reported as unknown).
std::vector<FileEntry> file_entries(const toml::table& root) {
  std::vector<FileEntry> entries;
  for (const auto& [name, node] : root) {
    const auto* section = node.as_table();
    if (section && is_section(name.str())) {
      for (const auto& [key, value] : *section) {
        entries.push_back({fmt::format("{}.{}", name.str(), key.str()), value.is_table(), &value,
                           value.source().begin});
      }
    } else {
      entries.push_back({std::string(name.str()), node.is_table(), &node, node.source().begin});
    }
  }
  std::stable_sort(entries.begin(), entries.end(), [](const FileEntry& a, const FileEntry& b) {
    return std::pair(a.position.line, a.position.column) < std::pair(b.position.line, b.position.column);
  });
  return entries;
}

void apply_file(CaseConfig& config, const toml::table& root) {
  for (const auto& entry : file_entries(root)) {
    const Origin origin{fmt::format("{}:{}", config.file.string(), entry.position.line), true};
    apply_setting(config, entry.dotted, entry.names_a_table, *entry.node, origin);
  }
}

// ---------------------------------------------------------------------------
// Overrides: "section.key=value".

std::string_view trimmed(std::string_view text) {
  constexpr std::string_view blanks = " \t\r\n";
  const auto first = text.find_first_not_of(blanks);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(blanks) - first + 1);
}

// A table {v = VALUE}: VALUE read as TOML if it is a TOML value, else as a bare
// string (so `solver.pressure_solver=cg` works without quotes).
toml::table override_value(std::string_view value) {
  try {
    toml::table parsed = toml::parse(fmt::format("v = {}", value), std::string_view{"--set"});
    if (parsed.size() == 1 && parsed.contains("v")) return parsed;
  } catch (const toml::parse_error&) {
    // not TOML: a bare word
  }
  toml::table bare;
  bare.insert("v", std::string(trimmed(value)));
  return bare;
}

void apply_override(CaseConfig& config, const std::string& override_text) {
  const Origin origin{fmt::format("--set {}", override_text), false};
  const auto equals = override_text.find('=');
  if (equals == std::string::npos) {
    throw CaseError(fmt::format("{}: expected section.key=value", origin.where));
  }
  const std::string_view text = override_text;
  const std::string_view dotted = trimmed(text.substr(0, equals));
  const toml::table value = override_value(text.substr(equals + 1));
  apply_setting(config, dotted, false, *value.get("v"), origin);
}

}  // namespace

CaseConfig read_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const toml::table root = parse_case_file(file);
  CaseConfig config;
  config.file = file;
  config.name = file.stem().string();
  apply_file(config, root);
  for (const auto& override_text : overrides) apply_override(config, override_text);
  return config;
}

}  // namespace eisph
