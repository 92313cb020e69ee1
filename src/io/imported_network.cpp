#include "io/imported_network.hpp"

#include <fmt/format.h>

#include <memory>
#include <type_traits>
#include <utility>

#include "io/yaml_writer.hpp"

namespace tcsim::io {

namespace {

std::string quoted(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}

YNode scalar(std::string text, bool is_quoted) {
  YNode n;
  n.kind = YNode::Kind::Scalar;
  n.scalar = std::move(text);
  n.quoted = is_quoted;
  return n;
}

// A fields() visitor that renders one spec as a YAML flow mapping, keeping the keys whose value
// differs from the documented default (all keys with `all`), so an imported element reads like a
// hand-written one. It builds the mapping as a tree (scalars as their text); Doc writes it.
class FlowMap {
 public:
  explicit FlowMap(bool all = false) : all_(all) { map_.kind = YNode::Kind::Map; }

  void num(const char* k, double& x, Num o) {
    // A bus's nominal voltage is data, not a choice: written even when it equals the default.
    if (all_ || !o.def || *o.def != x || std::string(k) == "v_kv")
      add(k, scalar(shortest(x), false));
  }
  void integer(const char* k, long& x, Int o) {
    if (all_ || !o.def || *o.def != x) add(k, scalar(std::to_string(x), false));
  }
  void text(const char* k, std::string& x, Text o) {
    if (all_ || !o.def || *o.def != x) add(k, scalar(x, true));
  }
  void flag(const char* k, bool& x, Flag o) {
    if (all_ || x != o.def) add(k, scalar(x ? "true" : "false", false));
  }
  void ref(const char* k, std::string& x, Ref) {
    if (!x.empty()) add(k, scalar(x, true));
  }
  void numlist(const char* k, std::vector<double>& x, Num, const char*) {
    if (x.empty()) return;
    YNode s;
    s.kind = YNode::Kind::Seq;
    for (double v : x) s.seq.push_back(scalar(shortest(v), false));
    add(k, std::move(s));
  }
  void textlist(const char* k, std::vector<std::string>& x, const char*) {
    if (x.empty()) return;
    YNode s;
    s.kind = YNode::Kind::Seq;
    for (const auto& v : x) s.seq.push_back(scalar(v, true));
    add(k, std::move(s));
  }
  void loc(SourceLoc&) {}
  template <class T>
  void sub(const char* k, T& x, Sub) {
    FlowMap m(all_);
    x.fields(m);
    if (!m.empty()) add(k, std::move(m.map_));
  }
  template <class T>
  void optional(const char* k, std::optional<T>& x, Num) {
    optional(k, x, "");
  }
  template <class T>
  void optional(const char* k, std::optional<T>& x, const char*) {
    if (!x) return;
    if constexpr (std::is_same_v<T, double>)
      add(k, scalar(shortest(*x), false));
    else if constexpr (std::is_same_v<T, long>)
      add(k, scalar(std::to_string(*x), false));
    else if constexpr (std::is_same_v<T, std::string>)
      add(k, scalar(*x, true));
    else
      sub(k, *x, {});
  }
  template <class T>
  void list(const char* k, std::vector<T>& x, const char*) {
    if (x.empty()) return;
    YNode s;
    s.kind = YNode::Kind::Seq;
    for (auto& e : x) {
      FlowMap m(all_);
      e.fields(m);
      s.seq.push_back(std::move(m.map_));
    }
    add(k, std::move(s));
  }

  bool empty() const { return map_.map.empty(); }
  YNode& map() { return map_; }

 private:
  void add(const char* k, YNode v) { map_.map.push_back(YEntry{scalar(k, false), std::move(v)}); }
  bool all_;
  YNode map_;
};

template <class T>
YNode render(T x, bool all = false) {  // by value: fields() takes its struct mutable
  FlowMap m(all);
  x.fields(m);
  return std::move(m.map());
}

// The case text, and the tree parse_yaml() makes of it: every node gets the line and column
// where its text starts, as yaml-cpp marks them (a flow collection at its bracket, a block
// mapping at its first key, a block list at its first "-"). `exact` turns false where the text
// holds something the tree would not reproduce (a text with control or non-ASCII bytes, a
// comment with a line break); the loader then parses the text instead.
class Doc {
 public:
  explicit Doc(std::shared_ptr<const std::string> file) : file_(std::move(file)) {}
  std::string text;
  bool exact = true;
  std::size_t nodes = 0;

  void append(const std::string& s) {  // text that holds no nodes (comments, line breaks)
    for (std::size_t i = s.find('\n'); i != std::string::npos; i = s.find('\n', i + 1))
      ++line_, line_start_ = text.size() + i + 1;
    text += s;
  }
  void comment(const std::string& s) {  // "  # s" to the end of the line
    if (s.find_first_of("\n\r") != std::string::npos) exact = false;
    text += "  # ";
    text += s;
  }
  void newline() {
    text += '\n';
    ++line_, line_start_ = text.size();
  }
  // A node written in flow style where the text stands.
  void flow(YNode& n) {
    place(n);
    switch (n.kind) {
      case YNode::Kind::Scalar:
        if (n.quoted) {
          for (const char c : n.scalar) {
            const auto u = static_cast<unsigned char>(c);
            if (u < 0x20 || u > 0x7e) exact = false;
          }
          text += quoted(n.scalar);
        } else {
          text += n.scalar;
        }
        break;
      case YNode::Kind::Map:
        text += '{';
        for (std::size_t i = 0; i < n.map.size(); ++i) {
          if (i) text += ", ";
          key(n.map[i].first);
          flow(n.map[i].second);
        }
        text += '}';
        break;
      case YNode::Kind::Seq:
        text += '[';
        for (std::size_t i = 0; i < n.seq.size(); ++i) {
          if (i) text += ", ";
          flow(n.seq[i]);
        }
        text += ']';
        break;
      case YNode::Kind::Null:
        break;
    }
  }
  void key(YNode& k) {  // "key: "
    place(k);
    text += k.scalar;
    text += ": ";
  }
  void place(YNode& n) {
    ++nodes;
    n.file = file_;
    n.line = line_;
    n.col = static_cast<int>(text.size() - line_start_) + 1;
  }

 private:
  std::shared_ptr<const std::string> file_;
  int line_ = 1;
  std::size_t line_start_ = 0;
};

YNode key_node(const char* k) { return scalar(k, false); }

// "key:" opening a block list, after a blank line.
YEntry open_list(Doc& d, const char* key) {
  d.newline();
  YEntry e{key_node(key), {}};
  d.place(e.first);
  d.text += key;
  d.text += ':';
  d.newline();
  e.second.kind = YNode::Kind::Seq;
  return e;
}

// "  - " starting element i of a block list (the list is where its first "-" is).
void open_item(Doc& d, YNode& list, std::size_t i) {
  d.text += "  ";
  if (i == 0) d.place(list);
  d.text += "- ";
}

// One list: "key:" then "  - {...}  # source" per element.
template <class T>
void write_list(Doc& d, YNode& root, const char* key, const std::vector<T>& items,
                const std::vector<std::string>& src) {
  if (items.empty()) return;
  YEntry e = open_list(d, key);
  e.second.seq.reserve(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    open_item(d, e.second, i);
    e.second.seq.push_back(render(items[i]));
    d.flow(e.second.seq.back());
    if (i < src.size() && !src[i].empty()) d.comment(src[i]);
    d.newline();
  }
  root.map.push_back(std::move(e));
}

// Generators; one with dynamic-model blocks as a block mapping, one key per line, each block
// followed by the source of its DYR record.
void write_generators(Doc& d, YNode& root, const ImportedNetwork& net) {
  const auto& gens = net.spec.generators;
  if (gens.empty()) return;
  YEntry list = open_list(d, "generators");
  for (std::size_t i = 0; i < gens.size(); ++i) {
    const std::string src = i < net.generator_src.size() ? net.generator_src[i] : "";
    const auto* blocks = i < net.generator_block_src.size() && !net.generator_block_src[i].empty()
                             ? &net.generator_block_src[i]
                             : nullptr;
    open_item(d, list.second, i);
    list.second.seq.push_back(render(gens[i]));
    YNode& g = list.second.seq.back();
    if (!blocks) {
      d.flow(g);
      if (!src.empty()) d.comment(src);
      d.newline();
      continue;
    }
    d.place(g);  // a block mapping is where its first key is
    bool first = true;
    for (auto& [k, v] : g.map) {
      if (!first) d.text += "    ";
      d.key(k);
      d.flow(v);
      std::string comment = first ? src : "";
      for (const auto& [block, bsrc] : *blocks)
        if (block == k.scalar) comment = bsrc;
      if (!comment.empty()) d.comment(comment);
      d.newline();
      first = false;
    }
  }
  root.map.push_back(std::move(list));
}

}  // namespace

void ImportErrors::add(const std::string& file, int line, const std::string& field,
                       const std::string& what) {
  if (messages.size() < Diagnostics::kMax)
    messages.push_back(line > 0 ? fmt::format("{}:{}: {}: {}", file, line, field, what)
                                : fmt::format("{}: {}: {}", file, field, what));
}

ImportedCase imported_case(const ImportedNetwork& net, const std::string& file) {
  Doc d(std::make_shared<const std::string>(file));
  for (const auto& h : net.header) d.append((h.empty() ? "#" : "# " + h) + '\n');
  ImportedCase out;
  YNode& root = out.tree;
  root.kind = YNode::Kind::Map;
  const CaseSpec& c = net.spec;
  auto top = [&](const char* key, YNode value) {
    YEntry e{key_node(key), std::move(value)};
    d.key(e.first);
    d.flow(e.second);
    d.newline();
    root.map.push_back(std::move(e));
  };
  d.place(root);  // a block mapping is where its first key is
  top("name", scalar(c.name, true));
  if (!c.description.empty()) top("description", scalar(c.description, true));
  top("base", render(c.base, true));
  write_list(d, root, "buses", c.buses, net.bus_src);
  write_list(d, root, "lines", c.lines, net.line_src);
  write_list(d, root, "transformers", c.transformers, net.transformer_src);
  write_list(d, root, "shunts", c.shunts, net.shunt_src);
  write_list(d, root, "loads", c.loads, net.load_src);
  write_generators(d, root, net);
  if (!net.dropped.empty()) {
    d.append("\n# Records not imported:\n");
    for (const auto& dr : net.dropped) {
      if (dr.find_first_of("\n\r") != std::string::npos) d.exact = false;
      d.append("#   " + dr + '\n');
    }
  }
  for (const auto& h : net.header)
    if (h.find_first_of("\n\r") != std::string::npos) d.exact = false;
  // The parser's own limits (yaml_tree.hpp) are then its to report.
  if (!d.exact || d.text.size() > kMaxFileBytes || d.nodes > kMaxNodes) root = YNode{};
  out.text = std::move(d.text);
  return out;
}

std::string write_case_yaml(const ImportedNetwork& net) { return imported_case(net, "").text; }

}  // namespace tcsim::io
