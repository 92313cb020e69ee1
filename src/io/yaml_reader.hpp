// The strict reader: a fields() visitor that fills a spec struct from a YNode map, checking
// types, ranges, choices and required keys, and rejecting keys the struct does not list.
// Generic over any T with `template <class V> void fields(V&)`, so model layers only declare
// their parameter blocks. Reference and id checks need the whole case and are done afterwards
// from what the reader records in ReadContext.
#pragma once

#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "io/fields.hpp"
#include "io/input_error.hpp"
#include "io/yaml_tree.hpp"

namespace tcsim::io {

struct ReadContext {
  explicit ReadContext(Diagnostics& d) : diag(d) {}
  Diagnostics& diag;
  struct RefUse {
    RefKind kind;
    std::string target;
    SourceLoc where;
  };
  struct IdDef {
    std::string list_path;  // e.g. "buses", "generators[G1].stages"
    std::string id;
    SourceLoc where;
  };
  std::vector<RefUse> refs;
  std::vector<IdDef> ids;
};

// Scalar parsing shared by the reader and tests; return an error text, empty on success.
std::string parse_double(const YNode& n, double& x);
std::string parse_long(const YNode& n, long& x);
std::string parse_bool(const YNode& n, bool& x);
std::string check_range(double x, const Num& o);
std::string describe(const YNode& n);  // "'abc'", "a mapping", ... for "got ..." messages

class Reader {
 public:
  // `node` must outlive the reader; a Null node reads as an empty map.
  Reader(const YNode& node, std::string path, ReadContext& ctx);

  void num(const char* key, double& x, Num o);
  void integer(const char* key, long& x, Int o);
  void text(const char* key, std::string& x, Text o);
  void flag(const char* key, bool& x, Flag o);
  void ref(const char* key, std::string& x, Ref o);
  void numlist(const char* key, std::vector<double>& x, Num element, const char* doc);
  void textlist(const char* key, std::vector<std::string>& x, const char* doc);
  void loc(SourceLoc& where) { where = node_.where(path_); }

  template <class T> void sub(const char* key, T& x, Sub o) {
    const YNode* n = take(key);
    if (!n) {
      if (o.required) missing(key);
      return;  // absent block: the struct's own defaults stay
    }
    read_struct(*n, child(key), x);
  }

  void optional(const char* key, std::optional<double>& x, Num o);
  template <class T> void optional(const char* key, std::optional<T>& x, const char* doc) {
    if constexpr (std::is_same_v<T, double>) {
      optional(key, x, Num{.doc = doc});
    } else {
      if (!node_.is_map() || !node_.find(key) || node_.find(key)->is_null()) {
        take(key);
        x.reset();
        return;
      }
      T v{};
      if constexpr (std::is_same_v<T, long>) integer(key, v, Int{.doc = doc});
      else if constexpr (std::is_same_v<T, std::string>) text(key, v, Text{.doc = doc});
      else sub(key, v, Sub{.required = true, .doc = doc});
      x = std::move(v);
    }
  }

  template <class T> void list(const char* key, std::vector<T>& x, const char*) {
    const YNode* n = take(key);
    if (!n) return;
    const std::string lpath = child(key);
    if (!n->is_seq()) return error(*n, lpath, "expected a list, got " + describe(*n));
    x.clear();
    x.reserve(n->seq.size());
    for (std::size_t i = 0; i < n->seq.size(); ++i) {
      const YNode& e = n->seq[i];
      const std::string* id = e.id();
      std::string epath = lpath + "[" + (id ? *id : "#" + std::to_string(i)) + "]";
      T item{};
      if (read_struct(e, epath, item) && id) {
        const YNode* idn = e.find("id");
        ctx_.ids.push_back({lpath, *id, idn->where(epath + ".id")});
      }
      x.push_back(std::move(item));
    }
  }

  // Reports keys that no field claimed. Call after fields().
  void finish();

 private:
  const YNode* take(const char* key);  // marks key as known; nullptr if absent or null
  std::string child(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  void error(const YNode& at, const std::string& path, const std::string& what);
  void missing(const char* key);
  bool scalar_or_error(const YNode& n, const std::string& path, const char* expected);

  template <class T> bool read_struct(const YNode& n, const std::string& path, T& x) {
    if (!n.is_map()) {
      error(n, path, "expected a mapping, got " + describe(n));
      return false;
    }
    Reader r(n, path, ctx_);
    x.fields(r);
    r.finish();
    return true;
  }

  const YNode& node_;
  std::string path_;
  ReadContext& ctx_;
  std::vector<std::string> known_;
};

}  // namespace tcsim::io
