#include "io/yaml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "io/suggest.hpp"

namespace tcsim::io {

std::string describe(const YNode& n) {
  switch (n.kind) {
    case YNode::Kind::Null: return "nothing (null)";
    case YNode::Kind::Map: return "a mapping";
    case YNode::Kind::Seq: return "a list";
    case YNode::Kind::Scalar: break;
  }
  std::string s = n.scalar.size() > 40 ? n.scalar.substr(0, 40) + "..." : n.scalar;
  return n.quoted ? fmt::format("the quoted text \"{}\"", s) : fmt::format("'{}'", s);
}

namespace {

bool is_yaml_nonfinite(const std::string& s) {
  static const char* const words[] = {".inf", "+.inf", "-.inf", ".nan", "inf", "+inf", "-inf", "nan",
                                      "infinity", "+infinity", "-infinity"};
  std::string l = s;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::any_of(std::begin(words), std::end(words), [&](const char* w) { return l == w; });
}

template <class T> bool parse_all(const std::string& s, T& x) {
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;  // YAML allows a leading '+'; from_chars does not
  auto r = std::from_chars(b, e, x);
  return r.ec == std::errc() && r.ptr == e && b != e;
}

std::string fmt_num(double x) { return fmt::format("{:g}", x); }

}  // namespace

std::string parse_double(const YNode& n, double& x) {
  if (!n.is_scalar() || n.quoted) return "expected a number, got " + describe(n);
  if (is_yaml_nonfinite(n.scalar)) return "must be a finite number, got " + describe(n);
  const char* b = n.scalar.data();
  const char* e = b + n.scalar.size();
  if (b != e && *b == '+') ++b;
  auto r = std::from_chars(b, e, x);
  if (r.ec == std::errc::result_out_of_range) return "number out of range, got " + describe(n);
  if (r.ec != std::errc() || r.ptr != e || b == e) return "expected a number, got " + describe(n);
  if (!std::isfinite(x)) return "must be a finite number, got " + describe(n);
  return {};
}

std::string parse_long(const YNode& n, long& x) {
  if (!n.is_scalar() || n.quoted) return "expected an integer, got " + describe(n);
  if (!parse_all(n.scalar, x)) {
    double d;
    if (parse_double(n, d).empty() && std::abs(d) > 9e18) return "integer out of range, got " + describe(n);
    return "expected an integer, got " + describe(n);
  }
  return {};
}

std::string parse_bool(const YNode& n, bool& x) {
  if (n.is_scalar() && !n.quoted) {
    const std::string& s = n.scalar;
    if (s == "true" || s == "True" || s == "TRUE") return x = true, std::string();
    if (s == "false" || s == "False" || s == "FALSE") return x = false, std::string();
  }
  return "expected true or false, got " + describe(n);
}

std::string check_range(double x, const Num& o) {
  const bool lo_bad = o.min_open ? !(x > o.min) : !(x >= o.min);
  const bool hi_bad = o.max_open ? !(x < o.max) : !(x <= o.max);
  if (!lo_bad && !hi_bad) return {};
  std::string range;
  if (std::isinf(o.max)) range = fmt::format("{} {}", o.min_open ? ">" : ">=", fmt_num(o.min));
  else if (std::isinf(o.min)) range = fmt::format("{} {}", o.max_open ? "<" : "<=", fmt_num(o.max));
  else range = fmt::format("in {}{}, {}{}", o.min_open ? "(" : "[", fmt_num(o.min), fmt_num(o.max), o.max_open ? ")" : "]");
  return fmt::format("must be {}, got {}", range, fmt_num(x));
}

Reader::Reader(const YNode& node, std::string path, ReadContext& ctx)
    : node_(node), path_(std::move(path)), ctx_(ctx) {}

const YNode* Reader::take(const char* key) {
  known_.emplace_back(key);
  const YNode* n = node_.is_map() ? node_.find(key) : nullptr;
  return n && !n->is_null() ? n : nullptr;
}

void Reader::error(const YNode& at, const std::string& path, const std::string& what) {
  ctx_.diag.error(at.where(path), what);
}

void Reader::missing(const char* key) { ctx_.diag.error(node_.where(child(key)), "required key missing"); }

bool Reader::scalar_or_error(const YNode& n, const std::string& path, const char* expected) {
  if (n.is_scalar()) return true;
  error(n, path, std::string("expected ") + expected + ", got " + describe(n));
  return false;
}

void Reader::num(const char* key, double& x, Num o) {
  const YNode* n = take(key);
  if (!n) {
    if (o.def) x = *o.def;
    else missing(key);
    return;
  }
  double v = 0;
  std::string err = parse_double(*n, v);
  if (err.empty()) err = check_range(v, o);
  if (!err.empty()) return error(*n, child(key), err);
  x = v;
}

void Reader::optional(const char* key, std::optional<double>& x, Num o) {
  x.reset();
  if (!take(key)) return;
  double v = 0;
  o.def.reset();
  num(key, v, o);
  x = v;
}

void Reader::integer(const char* key, long& x, Int o) {
  const YNode* n = take(key);
  if (!n) {
    if (o.def) x = *o.def;
    else missing(key);
    return;
  }
  long v = 0;
  std::string err = parse_long(*n, v);
  if (err.empty() && (v < o.min || v > o.max)) {
    if (o.max == std::numeric_limits<long>::max()) err = fmt::format("must be >= {}, got {}", o.min, v);
    else if (o.min == std::numeric_limits<long>::min()) err = fmt::format("must be <= {}, got {}", o.max, v);
    else err = fmt::format("must be in [{}, {}], got {}", o.min, o.max, v);
  }
  if (!err.empty()) return error(*n, child(key), err);
  x = v;
}

void Reader::text(const char* key, std::string& x, Text o) {
  const YNode* n = take(key);
  if (!n) {
    if (o.def) x = *o.def;
    else missing(key);
    return;
  }
  if (!scalar_or_error(*n, child(key), "text")) return;
  if (!o.choices.empty() && std::find(o.choices.begin(), o.choices.end(), n->scalar) == o.choices.end()) {
    std::string list;
    for (const auto& c : o.choices) list += (list.empty() ? "" : ", ") + c;
    return error(*n, child(key),
                 fmt::format("must be one of {}, got {}{}", list, describe(*n), did_you_mean(n->scalar, o.choices)));
  }
  if (!o.def && n->scalar.empty()) return error(*n, child(key), "must not be empty");
  x = n->scalar;
}

void Reader::flag(const char* key, bool& x, Flag o) {
  const YNode* n = take(key);
  if (!n) {
    x = o.def;
    return;
  }
  bool v = false;
  std::string err = parse_bool(*n, v);
  if (!err.empty()) return error(*n, child(key), err);
  x = v;
}

void Reader::ref(const char* key, std::string& x, Ref o) {
  const YNode* n = take(key);
  if (!n) {
    if (o.required) missing(key);
    x.clear();
    return;
  }
  if (!scalar_or_error(*n, child(key), "a name")) return;
  if (n->scalar.empty()) return error(*n, child(key), "must not be empty");
  x = n->scalar;
  ctx_.refs.push_back({o.kind, x, n->where(child(key))});
}

void Reader::numlist(const char* key, std::vector<double>& x, Num element, const char*) {
  const YNode* n = take(key);
  if (!n) return;
  if (!n->is_seq()) return error(*n, child(key), "expected a list of numbers, got " + describe(*n));
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < n->seq.size(); ++i) {
    double v = 0;
    std::string err = parse_double(n->seq[i], v);
    if (err.empty()) err = check_range(v, element);
    if (!err.empty()) {
      error(n->seq[i], fmt::format("{}[{}]", child(key), i), err);
      ok = false;
    }
    out.push_back(v);
  }
  if (ok) x = std::move(out);
}

void Reader::textlist(const char* key, std::vector<std::string>& x, const char*) {
  const YNode* n = take(key);
  if (!n) return;
  if (!n->is_seq()) return error(*n, child(key), "expected a list of text, got " + describe(*n));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n->seq.size(); ++i)
    if (scalar_or_error(n->seq[i], fmt::format("{}[{}]", child(key), i), "text")) out.push_back(n->seq[i].scalar);
  x = std::move(out);
}

void Reader::finish() {
  if (!node_.is_map()) return;
  for (const auto& [k, v] : node_.map) {
    if (ctx_.diag.full()) return;
    if (std::find(known_.begin(), known_.end(), k.scalar) != known_.end()) continue;
    std::string hint = did_you_mean(k.scalar, known_);
    if (hint.empty()) {
      std::string list;
      for (const auto& c : known_) list += (list.empty() ? "" : ", ") + c;
      hint = "; expected one of: " + list;
    }
    error(k, child(k.scalar.c_str()), fmt::format("unknown key '{}'{}", k.scalar, hint));
  }
}

}  // namespace tcsim::io
