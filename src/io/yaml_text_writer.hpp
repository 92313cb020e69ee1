// The resolved-case writer without yaml-cpp's emitter: the same fields() walk as io::Writer
// (yaml_writer.hpp), appending block-style YAML text straight to a string. Its output is the
// text io::Writer gives through YAML::Emitter, byte for byte (tested on every shipped case):
// two-space indents, a list's "- " two columns in from its key, empty maps and lists as {} and
// [], texts double-quoted. The emitter cost 140 M of the 2 060 M instructions of the NPCC
// fault run (111 kB of resolved case); this walk costs a few percent of that.
#pragma once

#include <charconv>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "io/fields.hpp"
#include "io/yaml_writer.hpp"  // io::append_shortest

namespace tcsim::io {

class TextWriter {
 public:
  explicit TextWriter(std::string& out) : out_(out) {}

  void num(const char* key, double& x, Num) {
    open_key(key);
    out_ += ' ';
    append_shortest(x);
  }
  void integer(const char* key, long& x, Int) {
    open_key(key);
    out_ += ' ';
    append_integer(x);
  }
  void text(const char* key, std::string& x, Text) {
    open_key(key);
    out_ += ' ';
    append_quoted(x);
  }
  void flag(const char* key, bool& x, Flag) {
    open_key(key);
    out_ += x ? " true" : " false";
  }
  void ref(const char* key, std::string& x, Ref o) {
    if (!x.empty() || o.required) text(key, x, {});
  }
  void numlist(const char* key, std::vector<double>& x, Num, const char*) {
    flow_list(key, x, [&](double v) { append_shortest(v); });
  }
  void textlist(const char* key, std::vector<std::string>& x, const char*) {
    flow_list(key, x, [&](const std::string& v) { append_quoted(v); });
  }
  void loc(SourceLoc&) {}

  template <class T>
  void sub(const char* key, T& x, Sub) {
    open_key(key);
    map_value(x, depth_indent() + 2);
  }
  template <class T>
  void optional(const char* key, std::optional<T>& x, Num) {
    optional(key, x, "");
  }
  template <class T>
  void optional(const char* key, std::optional<T>& x, const char*) {
    if (!x) return;
    if constexpr (std::is_same_v<T, double>)
      num(key, *x, {});
    else if constexpr (std::is_same_v<T, long>)
      integer(key, *x, {});
    else if constexpr (std::is_same_v<T, std::string>)
      text(key, *x, {});
    else
      sub(key, *x, {});
  }
  template <class T>
  void list(const char* key, std::vector<T>& x, const char*) {
    open_key(key);
    if (x.empty()) {
      out_ += " []";
      return;
    }
    const int dash = depth_indent() + 2;  // yaml-cpp indents a block list under its key
    for (auto& e : x) {
      out_ += '\n';
      out_.append(std::size_t(dash), ' ');
      out_ += "- ";
      Frame item{dash + 2, true, true};
      run(e, item);
    }
  }

  // The document: a top-level map, keys at column 0, no trailing newline (as YAML::Emitter).
  template <class T>
  void write_struct(T& x) {
    Frame top{0, true, false};
    top.top = true;
    run(x, top);
  }

  // Appends s double-quoted with yaml-cpp's escapes (exposed for the test).
  static void append_quoted(std::string& out, const std::string& s);

 private:
  struct Frame {
    int indent;         // column of this map's keys
    bool first;         // no key written yet
    bool inline_first;  // the first key goes on the line already started ("- ")
    bool top = false;   // the document itself: the first key starts the text
  };

  template <class T>
  void map_value(T& x, int indent) {
    Frame f{indent, true, false};
    run(x, f);
  }
  template <class T>
  void run(T& x, Frame& f) {
    Frame* outer = cur_;
    cur_ = &f;
    x.fields(*this);
    if (f.first) out_ += (f.inline_first || f.top) ? "{}" : " {}";
    cur_ = outer;
  }
  int depth_indent() const { return cur_->indent; }

  void open_key(const char* key) {
    Frame& f = *cur_;
    if (!(f.first && (f.inline_first || f.top))) {
      out_ += '\n';
      out_.append(std::size_t(f.indent), ' ');
    }
    f.first = false;
    out_ += key;
    out_ += ':';
  }
  void append_shortest(double x) { io::append_shortest(out_, x); }
  // key: [a, b, ...], each element written by put.
  template <class T, class Put>
  void flow_list(const char* key, const std::vector<T>& x, Put put) {
    open_key(key);
    out_ += " [";
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (i) out_ += ", ";
      put(x[i]);
    }
    out_ += ']';
  }
  void append_integer(long x) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    out_.append(buf, r.ptr);
  }
  void append_quoted(const std::string& s) { append_quoted(out_, s); }

  std::string& out_;
  Frame* cur_ = nullptr;
};

}  // namespace tcsim::io
