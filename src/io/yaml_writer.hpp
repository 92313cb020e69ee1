// The resolved-case writer: a fields() visitor that emits a validated spec as YAML with every
// default made explicit, so `case.resolved.yaml` reruns the same case even if defaults change.
// Loading its output gives back an equal spec (tested).
#pragma once

#include <yaml-cpp/emitter.h>

#include <charconv>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "io/fields.hpp"

namespace tcsim::io {

// Shortest text that reads back to the same double, appended to `out` (no temporary).
inline void append_shortest(std::string& out, double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}
inline std::string shortest(double x) {
  std::string s;
  append_shortest(s, x);
  return s;
}

class Writer {
 public:
  explicit Writer(YAML::Emitter& out) : out_(out) {}

  void num(const char* key, double& x, Num) { kv(key, shortest(x)); }
  void integer(const char* key, long& x, Int) { kv(key, std::to_string(x)); }
  void text(const char* key, std::string& x, Text) {
    out_ << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << x;
  }
  void flag(const char* key, bool& x, Flag) { out_ << YAML::Key << key << YAML::Value << x; }
  void ref(const char* key, std::string& x, Ref o) {
    if (!x.empty() || o.required) text(key, x, {});
  }
  void numlist(const char* key, std::vector<double>& x, Num, const char*) {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double v : x) out_ << shortest(v);
    out_ << YAML::EndSeq;
  }
  void textlist(const char* key, std::vector<std::string>& x, const char*) {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& v : x) out_ << YAML::DoubleQuoted << v;
    out_ << YAML::EndSeq;
  }
  void loc(SourceLoc&) {}

  template <class T> void sub(const char* key, T& x, Sub) {
    out_ << YAML::Key << key << YAML::Value;
    write_struct(x);
  }
  template <class T> void optional(const char* key, std::optional<T>& x, Num) { optional(key, x, ""); }
  template <class T> void optional(const char* key, std::optional<T>& x, const char*) {
    if (!x) return;
    if constexpr (std::is_same_v<T, double>) kv(key, shortest(*x));
    else if constexpr (std::is_same_v<T, long>) kv(key, std::to_string(*x));
    else if constexpr (std::is_same_v<T, std::string>) text(key, *x, {});
    else sub(key, *x, {});
  }
  template <class T> void list(const char* key, std::vector<T>& x, const char*) {
    out_ << YAML::Key << key << YAML::Value;
    if (x.empty()) {
      out_ << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
      return;
    }
    out_ << YAML::BeginSeq;
    for (auto& e : x) write_struct(e);
    out_ << YAML::EndSeq;
  }

  template <class T> void write_struct(T& x) {
    out_ << YAML::BeginMap;
    x.fields(*this);
    out_ << YAML::EndMap;
  }

 private:
  void kv(const char* key, const std::string& plain) { out_ << YAML::Key << key << YAML::Value << plain; }
  YAML::Emitter& out_;
};

}  // namespace tcsim::io
