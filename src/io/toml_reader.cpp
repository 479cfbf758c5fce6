#include "io/toml_reader.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <deque>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <unordered_set>
#include <utility>

#include <toml++/toml.h>

#include "io/file_bytes.h"

// The reader relies on toml++ reporting syntax errors as exceptions (Debian's compiled library does).
static_assert(TOML_EXCEPTIONS, "apex's TOML reader needs toml++ built with exceptions");

namespace apex {

struct TomlTable::Doc {
  struct Table {
    const toml::table* node;  // nullptr: stand-in for a missing table
    std::string path;         // dotted path from the root, "" for the root, "keyframe[2]" in table arrays
    int line;                 // header line (for "missing required key")
  };
  struct Missing {
    const toml::table* table;  // enclosing table, to scope finish() to a subtree
    std::string key;           // dotted path
    int line;
    bool selector;
  };
  std::string file;
  toml::table root;
  std::deque<Table> tables;  // indexed by TomlTable::id_; a deque, so that entry() references stay valid
  std::unordered_set<const toml::node*> read;  // every node a getter has returned
  std::vector<Missing> missing;                // in the order the loader asked
  std::vector<TomlOverride> overrides;         // values set in place of the file's: their errors name the option
};

namespace {

int src_line(const toml::source_region& r) { return static_cast<int>(r.begin.line); }

std::string a_type(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

// Shortest text that reads back as the same double: "0", "1", "60", "0.5".
std::string format(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string one_of(std::initializer_list<std::string_view> allowed) {
  std::string s = "must be one of ";
  bool first = true;
  for (std::string_view a : allowed) {
    s += (first ? "\"" : ", \"") + std::string(a) + "\"";
    first = false;
  }
  return s;
}

// TOML integers count as numbers: `mass_kg = 1470` must not need a ".0".
std::optional<double> as_number(const toml::node& n) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = n.as_floating_point()) return f->get();
  return std::nullopt;
}

int entry_line(const toml::table::const_iterator& it) {
  const int l = src_line(it->first.source());
  return l > 0 ? l : src_line(it->second.source());
}

}  // namespace

bool Range::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("must be in ") + (lo_open ? "(" : "[") + format(lo) + ", " + format(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string("must be ") + (lo_open ? "> " : ">= ") + format(lo);
  if (has_hi) return std::string("must be ") + (hi_open ? "< " : "<= ") + format(hi);
  return "";
}

struct TomlTable::Impl {
  static const Doc::Table& entry(const TomlTable& t) { return t.doc_->tables[t.id_]; }

  static TomlTable make(const TomlTable& parent, const toml::table* node, std::string path, int line) {
    parent.doc_->tables.push_back({node, std::move(path), line});
    return TomlTable(parent.doc_, parent.doc_->tables.size() - 1);
  }

  static std::string count(std::size_t n, const std::string& noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
  }

  [[noreturn]] static void raise(const TomlTable& t, int line, std::string key, std::string message) {
    // A value an option set is that option's error (`--set chassis.cg_height_m=45: must be in (0, 5]`), with the
    // file's line it replaced.
    for (const TomlOverride& o : t.doc_->overrides)
      if (o.key == key)
        throw InputError(Error{o.origin, 0, o.key + "=" + o.value,
                               message + " (in place of " + t.doc_->file + ":" + std::to_string(line) + ")"});
    throw InputError(Error{t.doc_->file, line, std::move(key), std::move(message)});
  }

  // "a.b.c" on table t -> (t.sub("a.b"), "c"); a key without dots -> (t, key).
  static std::pair<TomlTable, std::string_view> resolve(const TomlTable& t, std::string_view key) {
    const auto dot = key.rfind('.');
    if (dot == std::string_view::npos) return {t, key};
    return {t.sub(key.substr(0, dot)), key.substr(dot + 1)};
  }

  // A direct child of t: marked read when present; recorded as missing when required and absent. Reads from a
  // stand-in table return nullptr silently: its own absence is already recorded.
  static const toml::node* get(const TomlTable& t, std::string_view key, bool required, bool selector, int* line) {
    const Doc::Table& e = entry(t);
    if (!e.node) return nullptr;
    const auto it = e.node->find(key);
    if (it == e.node->end()) {
      if (required) t.doc_->missing.push_back({e.node, join(e.path, key), e.line, selector});
      return nullptr;
    }
    t.doc_->read.insert(&it->second);
    *line = entry_line(it);
    return &it->second;
  }

  // Finds a possibly dotted key without marking anything read; line is the key's, or its enclosing table's.
  static std::pair<const toml::node*, int> locate(const TomlTable& t, std::string_view key) {
    const Doc::Table& e = entry(t);
    const toml::table* tbl = e.node;
    int line = e.line;
    while (tbl) {
      const auto dot = key.find('.');
      const auto it = tbl->find(key.substr(0, dot));
      if (it == tbl->end()) break;
      if (dot == std::string_view::npos) return {&it->second, entry_line(it)};
      line = entry_line(it);
      tbl = it->second.as_table();
      key = key.substr(dot + 1);
    }
    return {nullptr, line};
  }

  static double checked_number(const TomlTable& t, const toml::node& n, const std::string& path, int line,
                               const Range& range) {
    const std::optional<double> v = as_number(n);
    if (!v) raise(t, line, path, "expected a number, got " + a_type(n));
    if (!std::isfinite(*v)) raise(t, line, path, "must be a finite number");
    if (!range.contains(*v)) raise(t, line, path, range.describe());
    return *v;
  }

  static bool checked_bool(const TomlTable& t, const toml::node& n, const std::string& path, int line) {
    const auto* b = n.as_boolean();
    if (!b) raise(t, line, path, "expected a boolean, got " + a_type(n));
    return b->get();
  }

  static std::string checked_string(const TomlTable& t, const toml::node& n, const std::string& path, int line,
                                    std::initializer_list<std::string_view> allowed) {
    const auto* s = n.as_string();
    if (!s) raise(t, line, path, "expected a string, got " + a_type(n));
    const std::string& v = s->get();
    if (allowed.size() > 0 && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      raise(t, line, path, one_of(allowed));
    }
    return v;
  }

  static std::string enum_value(const TomlTable& self, std::string_view key,
                                std::initializer_list<std::string_view> allowed, bool selector) {
    auto [t, k] = resolve(self, key);
    int line = 0;
    const toml::node* n = get(t, k, true, selector, &line);
    return n ? checked_string(t, *n, t.key_path(k), line, allowed) : std::string();
  }

  // A required array: nullptr (recorded missing) when absent, InputError when not an array.
  static const toml::array* array(const TomlTable& t, std::string_view k, const char* of_what, int* line,
                                  std::string* path) {
    const toml::node* n = get(t, k, true, false, line);
    if (!n) return nullptr;
    *path = t.key_path(k);
    const auto* arr = n->as_array();
    if (!arr) raise(t, *line, *path, std::string("expected an array of ") + of_what + ", got " + a_type(*n));
    return arr;
  }

  struct Unknown {
    int line = 0, column = 0;
    std::string key;
  };

  // Collects the tables of a subtree and its first unread key in file order. Arrays of tables that were read
  // are entered element by element; an unread key is reported itself, not its children.
  static void walk(const Doc& doc, const toml::table& tbl, const std::string& path,
                   std::unordered_set<const toml::table*>& tables, Unknown& first) {
    tables.insert(&tbl);
    for (auto it = tbl.begin(); it != tbl.end(); ++it) {
      const toml::node& n = it->second;
      const std::string key = join(path, it->first.str());
      if (!doc.read.count(&n)) {
        const int line = entry_line(it);
        const int column = static_cast<int>(it->first.source().begin.column);
        if (first.key.empty() || std::pair(line, column) < std::pair(first.line, first.column)) {
          first = {line, column, key};
        }
      } else if (const auto* sub = n.as_table()) {
        walk(doc, *sub, key, tables, first);
      } else if (const auto* arr = n.as_array(); arr && arr->is_array_of_tables()) {
        for (std::size_t i = 0; i < arr->size(); ++i) {
          walk(doc, *arr->get(i)->as_table(), key + "[" + std::to_string(i) + "]", tables, first);
        }
      }
    }
  }
};

TomlTable TomlTable::load(const std::string& path) {
  auto doc = std::make_shared<Doc>();
  doc->file = path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(Error{path, 0, "", cannot_open_message(path)});
  try {
    doc->root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const int line = src_line(e.source());
    if (line <= 0) throw InputError(Error{path, 0, "", "cannot open file"});  // toml++'s own open failure
    throw InputError(Error{path, line, "", "syntax error: " + std::string(e.description())});
  }
  doc->tables.push_back({&doc->root, "", 1});
  return TomlTable(std::move(doc), 0);
}

TomlTable TomlTable::load(const std::string& path, const std::vector<TomlOverride>& overrides) {
  TomlTable t = load(path);
  for (const TomlOverride& o : overrides) {
    auto fail = [&](const std::string& m) { throw InputError(Error{o.origin, 0, o.key, m}); };
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + o.value);
    } catch (const toml::parse_error& e) {
      const bool numeric = !o.value.empty() && std::strchr("+-.0123456789", o.value[0]) != nullptr;
      fail("bad value \"" + o.value + "\": " +
           (numeric ? "not a number (the unit is in the key's name: give the number alone)"
                    : "not a TOML value (a string needs quotes: --set " + o.key + "='\"" + o.value + "\"')"));
    }
    toml::table* table = &t.doc_->root;
    std::string_view rest = o.key;
    for (size_t dot; (dot = rest.find('.')) != std::string_view::npos; rest.remove_prefix(dot + 1)) {
      toml::node* n = table->get(rest.substr(0, dot));
      if (!n || !n->is_table()) fail("not a key of " + path);
      table = n->as_table();
    }
    toml::node* old = table->get(rest);
    if (!old || old->is_table()) fail("not a key of " + path);
    toml::node* v = parsed.get("v");
    const bool both_numbers = (old->is_number()) && v->is_number();
    if (!both_numbers && old->type() != v->type()) fail("value \"" + o.value + "\" is not of the file's type");
    // Keep the file's line for messages about the new value; integer overrides of a float key stay numbers.
    table->insert_or_assign(rest, std::move(*v));
    t.doc_->overrides.push_back(o);
  }
  return t;
}

const std::string& TomlTable::file() const { return doc_->file; }
std::string TomlTable::key_path(std::string_view key) const { return join(Impl::entry(*this).path, key); }
int TomlTable::line() const { return Impl::entry(*this).line; }
int TomlTable::line_of(std::string_view key) const { return Impl::locate(*this, key).second; }
bool TomlTable::has(std::string_view key) const { return Impl::locate(*this, key).first != nullptr; }

double TomlTable::number(std::string_view key, const Range& range) const {
  auto [t, k] = Impl::resolve(*this, key);
  int line = 0;
  const toml::node* n = Impl::get(t, k, true, false, &line);
  return n ? Impl::checked_number(t, *n, t.key_path(k), line, range) : std::numeric_limits<double>::quiet_NaN();
}

std::optional<double> TomlTable::optional_number(std::string_view key, const Range& range) const {
  auto [t, k] = Impl::resolve(*this, key);
  int line = 0;
  const toml::node* n = Impl::get(t, k, false, false, &line);
  if (!n) return std::nullopt;
  return Impl::checked_number(t, *n, t.key_path(k), line, range);
}

bool TomlTable::boolean(std::string_view key) const {
  auto [t, k] = Impl::resolve(*this, key);
  int line = 0;
  const toml::node* n = Impl::get(t, k, true, false, &line);
  return n ? Impl::checked_bool(t, *n, t.key_path(k), line) : false;
}

std::optional<bool> TomlTable::optional_boolean(std::string_view key) const {
  auto [t, k] = Impl::resolve(*this, key);
  int line = 0;
  const toml::node* n = Impl::get(t, k, false, false, &line);
  if (!n) return std::nullopt;
  return Impl::checked_bool(t, *n, t.key_path(k), line);
}

std::string TomlTable::string(std::string_view key) const { return Impl::enum_value(*this, key, {}, false); }

std::string TomlTable::string_enum(std::string_view key, std::initializer_list<std::string_view> allowed) const {
  return Impl::enum_value(*this, key, allowed, false);
}

std::string TomlTable::selector(std::string_view key, std::initializer_list<std::string_view> allowed) const {
  return Impl::enum_value(*this, key, allowed, true);
}

std::optional<std::string> TomlTable::optional_string_enum(std::string_view key,
                                                           std::initializer_list<std::string_view> allowed) const {
  auto [t, k] = Impl::resolve(*this, key);
  int line = 0;
  const toml::node* n = Impl::get(t, k, false, false, &line);
  if (!n) return std::nullopt;
  return Impl::checked_string(t, *n, t.key_path(k), line, allowed);
}

std::vector<std::string> TomlTable::string_array(std::string_view key, std::size_t min_size) const {
  auto [t, k] = Impl::resolve(*this, key);
  int line = 0;
  std::string path;
  const toml::array* arr = Impl::array(t, k, "strings", &line, &path);
  if (!arr) return {};
  std::vector<std::string> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& e = *arr->get(i);
    out.push_back(Impl::checked_string(t, e, path + "[" + std::to_string(i) + "]", src_line(e.source()), {}));
  }
  if (out.size() < min_size) Impl::raise(t, line, path, "must have at least " + Impl::count(min_size, "value"));
  return out;
}

std::vector<std::vector<double>> TomlTable::number_rows(std::string_view key, std::size_t columns, const Range& each,
                                                        std::size_t min_rows) const {
  auto [t, k] = Impl::resolve(*this, key);
  int line = 0;
  std::string path;
  const toml::array* arr = Impl::array(t, k, "arrays", &line, &path);
  if (!arr) return {};
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& row = *arr->get(i);
    const std::string row_path = path + "[" + std::to_string(i) + "]";
    const int row_line = src_line(row.source());
    const auto* r = row.as_array();
    if (!r || r->size() != columns) {
      Impl::raise(t, row_line, row_path, "expected an array of " + Impl::count(columns, "number"));
    }
    std::vector<double> v;
    for (std::size_t j = 0; j < columns; ++j) {
      const toml::node& e = *r->get(j);
      v.push_back(Impl::checked_number(t, e, row_path + "[" + std::to_string(j) + "]", row_line, each));
    }
    out.push_back(std::move(v));
  }
  if (out.size() < min_rows) Impl::raise(t, line, path, "must have at least " + Impl::count(min_rows, "row"));
  return out;
}

std::vector<TomlTable::KeyString> TomlTable::string_map() const {
  const Doc::Table& e = Impl::entry(*this);
  std::vector<KeyString> out;
  if (!e.node) return out;
  for (auto it = e.node->begin(); it != e.node->end(); ++it) {
    const std::string key(it->first.str());
    const int line = entry_line(it);
    doc_->read.insert(&it->second);
    out.push_back({key, Impl::checked_string(*this, it->second, key_path(key), line, {}), line});
  }
  std::sort(out.begin(), out.end(), [](const KeyString& a, const KeyString& b) { return a.line < b.line; });
  return out;
}

std::vector<double> TomlTable::number_array(std::string_view key, const Range& each, std::size_t min_size,
                                            Order order) const {
  auto [t, k] = Impl::resolve(*this, key);
  int line = 0;
  const toml::node* n = Impl::get(t, k, true, false, &line);
  if (!n) return {};
  const std::string path = t.key_path(k);
  const auto* arr = n->as_array();
  if (!arr) Impl::raise(t, line, path, "expected an array of numbers, got " + a_type(*n));
  std::vector<double> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& e = *arr->get(i);
    const int e_line = src_line(e.source());
    out.push_back(Impl::checked_number(t, e, path + "[" + std::to_string(i) + "]", e_line, each));
  }
  if (out.size() < min_size) {
    Impl::raise(t, line, path, "must have at least " + Impl::count(min_size, "value"));
  }
  for (std::size_t i = 1; i < out.size(); ++i) {
    if (order == Order::kAscending && !(out[i] > out[i - 1])) Impl::raise(t, line, path, "must be strictly ascending");
    if (order == Order::kDescending && !(out[i] < out[i - 1])) {
      Impl::raise(t, line, path, "must be strictly descending");
    }
  }
  return out;
}

TomlTable TomlTable::sub(std::string_view key) const {
  auto [t, k] = Impl::resolve(*this, key);
  int line = 0;
  const toml::node* n = Impl::get(t, k, true, false, &line);
  const std::string path = t.key_path(k);
  if (!n) return Impl::make(t, nullptr, path, t.line());
  const auto* tbl = n->as_table();
  if (!tbl) Impl::raise(t, line, path, "expected a table, got " + a_type(*n));
  return Impl::make(t, tbl, path, line);
}

std::vector<TomlTable> TomlTable::table_array(std::string_view key, std::size_t min_size) const {
  auto [t, k] = Impl::resolve(*this, key);
  int line = 0;
  const toml::node* n = Impl::get(t, k, true, false, &line);
  if (!n) return {};
  const std::string path = t.key_path(k);
  const auto* arr = n->as_array();
  if (!arr) Impl::raise(t, line, path, "expected an array of tables, got " + a_type(*n));
  std::vector<TomlTable> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& e = *arr->get(i);
    const std::string e_path = path + "[" + std::to_string(i) + "]";
    const int e_line = src_line(e.source());
    const auto* tbl = e.as_table();
    if (!tbl) Impl::raise(t, e_line, e_path, "expected a table, got " + a_type(e));
    out.push_back(Impl::make(t, tbl, e_path, e_line));
  }
  if (out.size() < min_size) {
    Impl::raise(t, line, path, "must have at least " + Impl::count(min_size, "table"));
  }
  return out;
}

void TomlTable::forbid(std::initializer_list<std::string_view> keys, std::string_view because) const {
  std::string_view worst;
  int worst_line = 0;
  for (std::string_view k : keys) {
    const auto [n, line] = Impl::locate(*this, k);
    if (n && (worst_line == 0 || line < worst_line)) {
      worst = k;
      worst_line = line;
    }
  }
  if (worst_line > 0) Impl::raise(*this, worst_line, key_path(worst), "is not used with " + std::string(because));
}

void TomlTable::finish() const {
  const Doc::Table& e = Impl::entry(*this);
  if (!e.node) return;
  std::unordered_set<const toml::table*> tables;
  Impl::Unknown first;
  Impl::walk(*doc_, *e.node, e.path, tables, first);
  for (const auto& m : doc_->missing) {
    if (m.selector && tables.count(m.table)) Impl::raise(*this, m.line, m.key, "missing required key");
  }
  if (!first.key.empty()) Impl::raise(*this, first.line, first.key, "unknown key");
  for (const auto& m : doc_->missing) {
    if (tables.count(m.table)) Impl::raise(*this, m.line, m.key, "missing required key");
  }
}

void TomlTable::fail(std::string_view key, const std::string& message) const {
  Impl::raise(*this, line_of(key), key_path(key), message);
}

void TomlTable::fail_element(std::string_view key, std::size_t index, const std::string& message) const {
  const auto [n, line] = Impl::locate(*this, key);
  int e_line = line;
  if (const auto* arr = n ? n->as_array() : nullptr; arr && index < arr->size()) {
    e_line = src_line(arr->get(index)->source());
  }
  Impl::raise(*this, e_line, key_path(key) + "[" + std::to_string(index) + "]", message);
}

std::string TomlTable::to_toml(const std::vector<std::pair<std::string, std::string>>& strings) const {
  toml::table root = doc_->root;  // a copy: this reader's document stays as loaded
  for (const auto& [key, value] : strings) {
    toml::table* table = &root;
    std::string_view rest = key;
    for (size_t dot; (dot = rest.find('.')) != std::string_view::npos; rest.remove_prefix(dot + 1)) {
      toml::node* n = table->get(rest.substr(0, dot));
      if (!n) n = &table->insert_or_assign(rest.substr(0, dot), toml::table{}).first->second;
      if (!n->is_table()) throw InputError(Error{doc_->file, 0, key, "is not inside a table"});
      table = n->as_table();
    }
    table->insert_or_assign(rest, value);
  }
  std::ostringstream out;
  out << toml::toml_formatter(root) << "\n";
  return out.str();
}

std::string toml_string(std::string_view s) {
  std::ostringstream out;
  out << toml::toml_formatter(toml::value<std::string>(std::string(s)));
  return out.str();
}

}  // namespace apex
