// The docs generator: a fields() visitor that turns the spec structs into docs/case-format.md
// (one table per section: key, type, unit, default, allowed values, description). A test
// regenerates it and compares with the committed file, so the docs cannot go stale.
#pragma once

#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "io/fields.hpp"

namespace tcsim::io {

// The unit a key's suffix names (`p_mw` -> "MW", `H_s` -> "s"), "" if none.
std::string unit_of(const std::string& key);

class DocsWriter {
 public:
  struct Row {
    std::string key, type, unit, def, range, doc;
  };
  struct Section {
    std::string path, doc;
    std::vector<Row> rows;
  };

  // Writes rows into out[at], the section of `path`; nested sections are appended to out.
  DocsWriter(std::vector<Section>& out, std::size_t at, std::string path)
      : out_(out), path_(std::move(path)), at_(at) {}

  void num(const char* key, double&, Num o);
  void integer(const char* key, long&, Int o);
  void text(const char* key, std::string&, Text o);
  void flag(const char* key, bool&, Flag o);
  void ref(const char* key, std::string&, Ref o);
  void numlist(const char* key, std::vector<double>&, Num element, const char* doc);
  void textlist(const char* key, std::vector<std::string>&, const char* doc);
  void loc(SourceLoc&) {}

  template <class T> void sub(const char* key, T&, Sub o) {
    section<T>(key, "", o.required ? "section, required" : "section", o.doc);
  }
  void optional(const char* key, std::optional<double>&, Num o);
  template <class T> void optional(const char* key, std::optional<T>& x, const char* doc) {
    if constexpr (std::is_same_v<T, double>) optional(key, x, Num{.doc = doc});
    else if constexpr (std::is_same_v<T, long> || std::is_same_v<T, std::string>)
      add({key, std::is_same_v<T, long> ? "integer" : "text", unit_of(key), "absent", "", doc});
    else section<T>(key, "", "section, optional", doc);
  }
  template <class T> void list(const char* key, std::vector<T>&, const char* doc) {
    section<T>(key, "[]", "list of mappings", doc);
  }

 private:
  template <class T> void section(const char* key, const char* suffix, const char* type, const char* doc) {
    const std::string p = (path_.empty() ? std::string() : path_ + ".") + key + suffix;
    add({key, type, "", "", "", std::string(doc) + " (see [`" + p + "`](#" + anchor(p) + "))"});
    std::size_t at = out_.size();
    out_.push_back({p, doc, {}});
    T tmp{};
    DocsWriter child(out_, at, p);
    tmp.fields(child);
  }
  void add(Row r);
  static std::string anchor(const std::string& path);

  std::vector<Section>& out_;
  std::string path_;
  std::size_t at_;
};

// The complete docs/case-format.md text.
std::string case_format_markdown();

}  // namespace tcsim::io
