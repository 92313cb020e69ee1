#include "io/case_loader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <unordered_set>

#include "io/psse_dyr.hpp"
#include "io/suggest.hpp"
#include "io/yaml_reader.hpp"
#include "io/yaml_text_writer.hpp"
#include "io/yaml_writer.hpp"

namespace tcsim::io {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxExtendsDepth = 32;

SourceLoc file_loc(const std::string& file, std::string path = "") { return SourceLoc{file, 1, 1, std::move(path)}; }

std::string canonical_key(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::path(path), ec);
  return ec ? fs::path(path).lexically_normal().string() : p.string();
}

// Reads at most kMaxFileBytes + 1 bytes: file sizes lie (/proc) and devices never end.
std::optional<std::string> read_limited(const std::string& path, const SourceLoc& at, Diagnostics& diag) {
  std::error_code ec;
  auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    diag.error(at, fmt::format("cannot open '{}': no such file", path));
    return std::nullopt;
  }
  if (!fs::is_regular_file(st)) {
    diag.error(at, fmt::format("'{}' is not a regular file", path));
    return std::nullopt;
  }
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    diag.error(at, fmt::format("cannot read '{}'", path));
    return std::nullopt;
  }
  std::string s;
  char buf[1 << 16];
  while (s.size() <= kMaxFileBytes && f.read(buf, sizeof buf).gcount() > 0) s.append(buf, std::size_t(f.gcount()));
  if (s.size() > kMaxFileBytes) {
    diag.error(file_loc(path), fmt::format("file is larger than {} MiB", kMaxFileBytes >> 20));
    return std::nullopt;
  }
  return s;
}

class Merger {
 public:
  explicit Merger(Diagnostics& d) : diag_(d) {}

  // `at`: where the file was named (the extends value; the file itself at top level).
  YNode file(const std::string& path, const SourceLoc& at) {
    auto text = read_limited(path, at, diag_);
    if (!text) return {};
    return document(*text, path);
  }

  YNode document(const std::string& text, const std::string& path) {
    const std::size_t before = diag_.count();
    return tree(parse_yaml(text, path, diag_), path, before);
  }

  // A parsed document: its `extends:` bases merged under it.
  YNode tree(YNode root, const std::string& path, std::size_t before) {
    if (root.is_null()) {
      if (diag_.count() == before) diag_.error(file_loc(path), "the document is empty");
      return {};
    }
    if (!root.is_map()) {
      diag_.error(root.where(""), "expected a mapping at the top level, got " + describe(root));
      return {};
    }
    auto it = std::find_if(root.map.begin(), root.map.end(), [](auto& kv) { return kv.first.scalar == "extends"; });
    if (it == root.map.end()) return root;
    YNode ext = std::move(it->second);
    root.map.erase(it);

    std::vector<const YNode*> names;
    if (ext.is_scalar()) names.push_back(&ext);
    else if (ext.is_seq()) for (const auto& e : ext.seq) names.push_back(&e);
    for (const YNode* n : names)
      if (!n->is_scalar() || n->scalar.empty()) {
        diag_.error(n->where("extends"), "expected a file name, got " + describe(*n));
        return {};
      }
    if (names.empty()) {
      diag_.error(ext.where("extends"), "expected a file name or a list of them, got " + describe(ext));
      return {};
    }

    chain_.push_back({canonical_key(path), path});
    YNode merged;
    bool ok = true;
    for (std::size_t ni = 0; ni < names.size(); ++ni) {
      const YNode* n = names[ni];
      const std::string base = (fs::path(path).parent_path() / n->scalar).lexically_normal().string();
      if (has_ext(base, ".dyr")) {
        diag_.error(n->where("extends"), "a PSS/E DYR file extends together with its RAW file: "
                                         "list it right after the .raw file");
        ok = false;
        break;
      }
      if (has_ext(base, ".raw")) {
        // A PSS/E RAW file (and the DYR files listed right after it), imported in memory as
        // `tcsim import` would write it.
        std::vector<std::string> dyrs;
        while (ni + 1 < names.size()) {
          const std::string d = (fs::path(path).parent_path() / names[ni + 1]->scalar).lexically_normal().string();
          if (!has_ext(d, ".dyr")) break;
          dyrs.push_back(d);
          ++ni;
        }
        YNode b = imported(base, dyrs, n->where("extends"));
        if (b.is_null()) {
          ok = false;
          break;
        }
        if (merged.is_null()) merged = std::move(b);
        else merge_into(merged, std::move(b));
        continue;
      }
      const std::string key = canonical_key(base);
      auto cyc = std::find_if(chain_.begin(), chain_.end(), [&](auto& c) { return c.first == key; });
      if (cyc != chain_.end()) {
        std::string loop;
        for (auto c = cyc; c != chain_.end(); ++c) loop += c->second + " -> ";
        diag_.error(n->where("extends"), "extends cycle: " + loop + base);
        ok = false;
        break;
      }
      if (chain_.size() >= kMaxExtendsDepth) {
        diag_.error(n->where("extends"), fmt::format("extends chain deeper than {} files", kMaxExtendsDepth));
        ok = false;
        break;
      }
      YNode b = file(base, n->where("extends"));
      if (b.is_null()) {
        ok = false;
        break;
      }
      if (merged.is_null()) merged = std::move(b);
      else merge_into(merged, std::move(b));
    }
    chain_.pop_back();
    if (!ok) return {};
    merge_into(merged, std::move(root));
    return merged;
  }

  std::vector<std::string> warnings;  // of the in-memory imports

 private:
  static bool has_ext(const std::string& p, const char* ext) {
    std::string e = fs::path(p).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e == ext;
  }

  YNode imported(const std::string& raw, const std::vector<std::string>& dyrs, const SourceLoc& at) {
    std::vector<std::string> files{raw};
    files.insert(files.end(), dyrs.begin(), dyrs.end());
    for (const auto& f : files)
      if (std::error_code ec; !fs::is_regular_file(f, ec)) {
        diag_.error(at, fmt::format("cannot open '{}': no such file", f));
        return {};
      }
    try {
      ImportedNetwork net = import_psse(raw, dyrs);
      warnings.insert(warnings.end(), net.warnings.begin(), net.warnings.end());
      // The tree of the text `tcsim import` would write, built with it (not parsed back).
      ImportedCase c = imported_case(net, raw + " (imported)");
      if (c.tree.is_null()) return document(c.text, raw + " (imported)");
      return tree(std::move(c.tree), raw + " (imported)", diag_.count());
    } catch (const InputError& e) {
      for (const auto& m : e.messages()) diag_.message(m);
    }
    return {};
  }

  Diagnostics& diag_;
  std::vector<std::pair<std::string, std::string>> chain_;  // (canonical, as displayed)
};

// --- overrides -------------------------------------------------------------------------------

struct Segment {
  std::string text;
  std::size_t col;  // 0-based position in the override text
};

// "a.b[G1].c" or "a.b.G1.c" -> a, b, G1, c. Brackets allow dots inside ids.
std::optional<std::vector<Segment>> split_path(const std::string& p, std::string& err, std::size_t& err_col) {
  std::vector<Segment> out;
  std::size_t i = 0;
  while (i < p.size()) {
    if (p[i] == '[') {
      std::size_t close = p.find(']', i);
      if (close == std::string::npos) return err = "unclosed '['", err_col = i, std::nullopt;
      out.push_back({p.substr(i + 1, close - i - 1), i + 1});
      i = close + 1;
      if (i < p.size() && p[i] == '.') ++i;
      else if (i < p.size() && p[i] != '[') return err = "expected '.' or '[' after ']'", err_col = i, std::nullopt;
    } else {
      std::size_t end = p.find_first_of(".[", i);
      if (end == std::string::npos) end = p.size();
      out.push_back({p.substr(i, end - i), i});
      i = end;
      if (i < p.size() && p[i] == '.') ++i;
    }
    if (out.back().text.empty()) return err = "empty path segment", err_col = out.back().col, std::nullopt;
    if (i == p.size() && p.back() == '.') return err = "path ends with '.'", err_col = i - 1, std::nullopt;
  }
  if (out.empty()) return err = "empty path", err_col = 0, std::nullopt;
  return out;
}

void relocate(YNode& n, const std::shared_ptr<const std::string>& file) {
  n.file = file;
  for (auto& [k, v] : n.map) relocate(k, file), relocate(v, file);
  for (auto& e : n.seq) relocate(e, file);
}

// --- whole-case checks -----------------------------------------------------------------------

std::optional<RefKind> kind_of_list(const std::string& path) {
  if (path == "buses") return RefKind::Bus;
  if (path == "lines" || path == "transformers" || path == "tcscs") return RefKind::Branch;
  if (path == "generators") return RefKind::Generator;
  if (path == "loads") return RefKind::Load;
  return std::nullopt;
}

const char* kind_word(RefKind k) {
  switch (k) {
    case RefKind::Bus: return "bus";
    case RefKind::Branch: return "branch";
    case RefKind::Generator: return "generator";
    case RefKind::Load: return "load";
    case RefKind::Component: return "component";
  }
  return "?";
}

void check_ids_and_refs(const ReadContext& ctx, Diagnostics& diag) {
  // Ids are unique per list, except that lines and transformers share the branch namespace.
  std::map<std::string, std::map<std::string, const ReadContext::IdDef*>> spaces;
  std::map<RefKind, std::vector<std::string>> targets;
  std::map<RefKind, std::unordered_set<std::string>> target_set;
  for (const auto& d : ctx.ids) {
    auto kind = kind_of_list(d.list_path);
    const std::string space = kind == RefKind::Branch ? "branch" : d.list_path;
    auto [it, fresh] = spaces[space].emplace(d.id, &d);
    if (!fresh) {
      const SourceLoc& first = it->second->where;
      diag.error(d.where, fmt::format("duplicate {}id '{}' (first defined at {}:{}:{} in {})",
                                      kind == RefKind::Branch ? "branch " : "", d.id, first.file, first.line,
                                      first.col, it->second->list_path));
      continue;
    }
    auto add = [&](RefKind k) { targets[k].push_back(d.id), target_set[k].insert(d.id); };
    if (kind) add(*kind);
    if (d.list_path.find_first_of(".[") == std::string::npos) add(RefKind::Component);
  }
  for (const auto& r : ctx.refs) {
    if (diag.full()) return;
    const auto& ids = targets[r.kind];
    if (!target_set[r.kind].count(r.target))
      diag.error(r.where, fmt::format("no {} '{}'{}", kind_word(r.kind), r.target, did_you_mean(r.target, ids)));
  }
}

void check_case(const CaseSpec& c, Diagnostics& diag) {
  const GeneratorSpec* slack = nullptr;
  for (const auto& g : c.generators) {
    if (!g.slack) continue;
    if (slack) {
      SourceLoc w = g.where;
      w.path += ".slack";
      diag.error(w, fmt::format("more than one slack generator ('{}' is already the slack)", slack->id));
    } else {
      slack = &g;
    }
  }
  if (!c.generators.empty() && !slack) {
    SourceLoc w = c.generators.front().where;
    w.path = "generators";
    diag.error(w, "no slack generator: mark exactly one with `slack: true`");
  }
  auto at = [](SourceLoc w, const char* key) { return w.path += std::string(".") + key, w; };
  for (const auto& l : c.lines) {
    const bool totals = l.r_pu != 0 || l.x_pu != 0 || l.b_pu != 0;
    const bool per_km = l.r_pu_per_km != 0 || l.x_pu_per_km != 0 || l.b_pu_per_km != 0;
    if (l.length_km && totals)
      diag.error(at(l.where, "length_km"), "give either totals (r_pu, x_pu, b_pu) or per-km values with length_km, not both");
    else if (!l.length_km && per_km)
      diag.error(at(l.where, "length_km"), "the *_per_km values need length_km");
    else if (l.r_total() == 0 && l.x_total() == 0)
      diag.error(at(l.where, "x_pu"), "zero series impedance");
  }
  auto self_loop = [&](const auto& branches, const char* what) {
    for (const auto& b : branches)
      if (b.from == b.to) diag.error(at(b.where, "to"), fmt::format("{} connects bus '{}' to itself", what, b.from));
  };
  self_loop(c.lines, "line");
  self_loop(c.transformers, "transformer");
}

std::string resolved_text(const CaseSpec& spec, const std::vector<std::string>& overrides) {
  auto one_line = [](std::string s) {
    for (char& ch : s)
      if ((unsigned char)ch < 0x20) ch = ' ';
    return s;
  };
  std::string head = "# tcsim resolved case: " + one_line(spec.source_file) + "\n";
  for (const auto& o : overrides) head += "# --set " + one_line(o) + "\n";
  // The text YAML::Emitter gave through io::Writer, written directly (yaml_text_writer.hpp).
  CaseSpec copy = spec;
  std::string out = std::move(head);
  out.reserve(out.size() + (std::size_t(64) << 10));
  TextWriter(out).write_struct(copy);
  return out + "\n";
}

CaseSpec finish(YNode root, const std::string& name, const std::vector<std::string>& overrides, Diagnostics& diag,
                std::vector<std::string> import_warnings = {}) {
  diag.throw_if_any();
  for (std::size_t i = 0; i < overrides.size(); ++i) apply_override(root, overrides[i], int(i + 1), diag);
  diag.throw_if_any();
  CaseSpec spec;
  ReadContext ctx(diag);
  Reader r(root, "", ctx);
  spec.fields(r);
  r.finish();
  // record.dt's default depends on the formulation (case_spec.hpp kEmtRecordDt).
  const YNode* rec = root.find("record");
  if (spec.simulation.formulation == "emt" && !(rec && rec->is_map() && rec->find("dt")))
    spec.record.dt = kEmtRecordDt;
  check_ids_and_refs(ctx, diag);
  // Case-level rules only make sense on a spec whose fields all read correctly.
  if (diag.empty()) check_case(spec, diag);
  diag.throw_if_any();
  spec.source_file = name;
  spec.resolved_yaml = resolved_text(spec, overrides);
  spec.import_warnings = std::move(import_warnings);
  return spec;
}

}  // namespace

YNode load_merged(const std::string& path, Diagnostics& diag) {
  Merger m(diag);
  return m.file(path, file_loc(path));
}

namespace {

struct ParsedOverride {
  std::vector<Segment> segs;
  YNode value;
  std::size_t eq;  // position of '='
};

// "path.to.key=value" split into its path segments and its YAML value, or nullopt after
// reporting why not.
std::optional<ParsedOverride> parse_override(const std::string& text, int index, Diagnostics& diag) {
  auto loc = [&](std::size_t col, std::string path) { return SourceLoc{"--set", index, int(col) + 1, std::move(path)}; };
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) {
    diag.error(loc(0, "(override)"), "expected path.to.key=value, got '" + text + "'");
    return std::nullopt;
  }
  std::string err;
  std::size_t err_col = 0;
  auto segs = split_path(text.substr(0, eq), err, err_col);
  if (!segs) {
    diag.error(loc(err_col, "(override)"), err + " in '" + text.substr(0, eq) + "'");
    return std::nullopt;
  }
  Diagnostics value_diag;
  YNode value = parse_yaml(text.substr(eq + 1), "--set", value_diag, index - 1, int(eq + 1));
  if (!value_diag.empty()) {
    diag.error(loc(eq + 1, text.substr(0, eq)), "value is not valid YAML: '" + text.substr(eq + 1) + "'");
    return std::nullopt;
  }
  if (int(segs->size()) + depth(value) > kMaxDepth) {
    diag.error(loc(0, text.substr(0, eq)), fmt::format("nesting deeper than {} levels", kMaxDepth));
    return std::nullopt;
  }
  return ParsedOverride{std::move(*segs), std::move(value), eq};
}

}  // namespace

void apply_override(YNode& root, const std::string& text, int index, Diagnostics& diag) {
  auto loc = [&](std::size_t col, std::string path) { return SourceLoc{"--set", index, int(col) + 1, std::move(path)}; };
  auto parsed = parse_override(text, index, diag);
  if (!parsed) return;
  auto& segs = parsed->segs;
  YNode& value = parsed->value;
  const std::size_t eq = parsed->eq;

  auto file = std::make_shared<const std::string>("--set");
  auto fresh = [&](YNode::Kind kind, std::size_t col) {
    YNode n;
    n.kind = kind;
    n.file = file;
    n.line = index;
    n.col = int(col) + 1;
    return n;
  };
  YNode* cur = &root;
  std::string walked;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const Segment& s = segs[i];
    const bool last = i + 1 == segs.size();
    if (cur->is_null()) *cur = fresh(YNode::Kind::Map, s.col);
    YNode* next = nullptr;
    std::string next_path;
    if (cur->is_map()) {
      next = cur->find(s.text);
      if (!next) {
        YNode key = fresh(YNode::Kind::Scalar, s.col);
        key.scalar = s.text;
        cur->map.push_back(YEntry{std::move(key), fresh(last ? YNode::Kind::Null : YNode::Kind::Map, s.col)});
        next = &cur->map.back().second;
      }
      next_path = walked.empty() ? s.text : walked + "." + s.text;
    } else if (cur->is_seq()) {
      std::vector<std::string> ids;
      for (auto& e : cur->seq)
        if (const std::string* id = e.id()) {
          ids.push_back(*id);
          if (*id == s.text) next = &e;
        }
      if (!next)
        return diag.error(loc(s.col, walked),
                          fmt::format("no element with id '{}' in {}{}", s.text, walked, did_you_mean(s.text, ids)));
      next_path = walked + "[" + s.text + "]";
    } else {
      return diag.error(loc(s.col, walked), fmt::format("is {}, it has no key '{}'", describe(*cur), s.text));
    }
    cur = next;
    walked = std::move(next_path);
  }
  relocate(value, file);
  if (value.is_null()) value.line = index, value.col = int(eq) + 2;
  *cur = std::move(value);
}

YNode overrides_fragment(const YNode& doc, const std::vector<std::string>& overrides, Diagnostics& diag) {
  YNode frag;
  frag.kind = YNode::Kind::Map;
  auto scalar = [](const std::string& text) {
    YNode n;
    n.kind = YNode::Kind::Scalar;
    n.scalar = text;
    return n;
  };
  for (std::size_t k = 0; k < overrides.size(); ++k) {
    auto parsed = parse_override(overrides[k], int(k + 1), diag);
    if (!parsed) continue;
    const YNode* d = &doc;  // the same place in the document, while it has one
    YNode* f = &frag;
    for (const Segment& s : parsed->segs) {
      if (d && d->is_seq()) {  // a list by id in the document: a list element with that id here
        const YNode* next = nullptr;
        for (const auto& e : d->seq)
          if (const std::string* id = e.id(); id && *id == s.text) next = &e;
        if (!next) {
          diag.error(SourceLoc{"--set", int(k + 1), int(s.col) + 1, s.text}, "no element with id '" + s.text + "'");
          break;
        }
        d = next;
        if (!f->is_seq()) *f = YNode{.kind = YNode::Kind::Seq};
        YNode* elem = nullptr;
        for (auto& e : f->seq)
          if (const std::string* id = e.id(); id && *id == s.text) elem = &e;
        if (!elem) {
          YNode e{.kind = YNode::Kind::Map};
          e.map.push_back(YEntry{scalar("id"), scalar(s.text)});
          f->seq.push_back(std::move(e));
          elem = &f->seq.back();
        }
        f = elem;
      } else {
        d = d && d->is_map() ? d->find(s.text) : nullptr;
        if (!f->is_map()) *f = YNode{.kind = YNode::Kind::Map};
        YNode* next = f->find(s.text);
        if (!next) {
          f->map.push_back(YEntry{scalar(s.text), YNode{}});
          next = &f->map.back().second;
        }
        f = next;
      }
    }
    *f = std::move(parsed->value);
  }
  return frag;
}

CaseSpec load_case(const std::string& path, const std::vector<std::string>& overrides) {
  Diagnostics diag;
  Merger m(diag);
  YNode root = m.file(path, file_loc(path));
  return finish(std::move(root), path, overrides, diag, std::move(m.warnings));
}

CaseSpec load_case_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  Diagnostics diag;
  Merger m(diag);
  YNode root = m.document(text, name);
  return finish(std::move(root), name, overrides, diag, std::move(m.warnings));
}

}  // namespace tcsim::io
