// PSS/E DYR reader: records onto the generators of an imported network (see psse_dyr.hpp and
// docs/import.md, "PSS/E DYR").
#include "io/psse_dyr.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>

#include "io/psse_raw.hpp"
#include "io/yaml_writer.hpp"

namespace tcsim::io {

const char* dyr_role_name(DyrRole r) {
  switch (r) {
    case DyrRole::Machine:
      return "machine";
    case DyrRole::Exciter:
      return "exciter";
    case DyrRole::Governor:
      return "governor";
    case DyrRole::Stabiliser:
      return "stabiliser";
  }
  return "?";
}

namespace detail {
DyrRole role_of_block(const std::string& block) {
  auto starts = [&](const char* p) { return block.rfind(p, 0) == 0; };
  if (starts("machine_")) return DyrRole::Machine;
  if (starts("exciter_")) return DyrRole::Exciter;
  if (starts("governor_")) return DyrRole::Governor;
  if (starts("stabiliser_")) return DyrRole::Stabiliser;
  throw std::logic_error("DYR table: block '" + block +
                         "' is not machine_*, exciter_*, governor_* or stabiliser_*");
}
}  // namespace detail

const std::vector<DyrModel>& dyr_models() {
  // One row per model whose parameter struct carries kDyrModel / kDyrFields (issue 11 contract);
  // rows are added as the models land.
  static const std::vector<DyrModel> table = [] {
    std::vector<DyrModel> t = {
        dyr_model("machine_genrou", &GeneratorSpec::machine_genrou),
        dyr_model("machine_gensal", &GeneratorSpec::machine_gensal),
        dyr_model("machine_gencls", &GeneratorSpec::machine_gencls),
        dyr_model("exciter_ieeex1", &GeneratorSpec::exciter_ieeex1),
        dyr_model("exciter_esdc2a", &GeneratorSpec::exciter_esdc2a),
        dyr_model("exciter_exdc2", &GeneratorSpec::exciter_exdc2),
        dyr_model("exciter_sexs", &GeneratorSpec::exciter_sexs),
        dyr_model("exciter_exst1", &GeneratorSpec::exciter_exst1),
        dyr_model("exciter_esst3a", &GeneratorSpec::exciter_esst3a),
        dyr_model("governor_tgov1", &GeneratorSpec::governor_tgov1),
        dyr_model("governor_ieeeg1", &GeneratorSpec::governor_ieeeg1),
        dyr_model("stabiliser_ieeest", &GeneratorSpec::stabiliser_ieeest),
        dyr_model("stabiliser_st2cut", &GeneratorSpec::stabiliser_st2cut),
    };
    // PSS/E's machines take their source resistance from the RAW ZSORCE, GENCLS its X'd too.
    for (auto& m : t)
      if (m.role == DyrRole::Machine) m.zsorce_r_key = "Ra_pu";
    for (auto& m : t)
      if (m.model == "GENCLS") m.zsorce_x_key = "Xd_p_pu";
    return t;
  }();
  return table;
}

namespace {

struct Token {
  std::string text;
  int line = 0, col = 0;  // 1-based
  bool quoted = false;
};

struct DyrRecord {
  std::vector<Token> tok;
  int line = 0, last_line = 0;
  std::string text;  // as read, blank runs collapsed (for the comment)
};

std::string upper_trim(std::string s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  s = s.substr(a, s.find_last_not_of(" \t") - a + 1);
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// An element id from a PSS/E identifier, as the RAW reader makes it: trimmed, blanks as '_'.
std::string ident(const std::string& raw) {
  std::string s = raw;
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "1";
  s = s.substr(a, s.find_last_not_of(" \t") - a + 1);
  for (char& c : s)
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  return s;
}

// Splits the file into records: tokens separated by blanks or commas, 'quoted' text one token,
// a '/' outside quotes ends the record and the rest of its line is a comment. PSS/E 34's "@!"
// comment lines are skipped.
std::vector<DyrRecord> split_records(const std::vector<std::string>& lines) {
  std::vector<DyrRecord> out;
  DyrRecord cur;
  auto close = [&](int line) {
    if (!cur.tok.empty()) {
      cur.last_line = line;
      out.push_back(std::move(cur));
    }
    cur = DyrRecord{};
  };
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const std::string& l = lines[li];
    const int ln = static_cast<int>(li) + 1;
    if (l.rfind("@!", 0) == 0) continue;
    std::size_t i = 0;
    while (i < l.size()) {
      const char c = l[i];
      if (std::isspace(static_cast<unsigned char>(c)) || c == ',') {
        ++i;
        continue;
      }
      if (c == '/') {
        close(ln);
        break;  // the rest of the line is a comment
      }
      Token t{.text = {}, .line = ln, .col = static_cast<int>(i) + 1, .quoted = false};
      if (c == '\'' || c == '"') {
        const auto end = l.find(c, i + 1);
        t.text = l.substr(i + 1, end == std::string::npos ? std::string::npos : end - i - 1);
        t.quoted = true;
        i = end == std::string::npos ? l.size() : end + 1;
      } else {
        while (i < l.size() && l[i] != ',' && l[i] != '/' &&
               !std::isspace(static_cast<unsigned char>(l[i])))
          t.text += l[i++];
      }
      if (cur.tok.empty()) cur.line = ln;
      const std::string shown = t.quoted ? "'" + t.text + "'" : t.text;
      cur.text += (cur.text.empty() ? "" : " ") + shown;
      cur.tok.push_back(std::move(t));
    }
  }
  if (!cur.tok.empty()) {
    cur.last_line = static_cast<int>(lines.size());
    out.push_back(std::move(cur));  // no closing '/': read anyway (the error is the count)
  }
  return out;
}

bool as_number(const std::string& s, double& x) {
  if (s.empty()) return false;
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && std::isfinite(x);
}

// PSS/E models we know of but do not have, by role, to say what the generator keeps instead.
// (PSS/E Model Library names; the list only words the warning, it decides nothing.)
const char* unsupported_role(const std::string& model) {
  static const std::map<std::string, DyrRole> known = {
      {"GENSAE", DyrRole::Machine},   {"GENROE", DyrRole::Machine},  {"GENTPJ", DyrRole::Machine},
      {"GENTPF", DyrRole::Machine},   {"GENDCO", DyrRole::Machine},  {"EXDC1", DyrRole::Exciter},
      {"ESDC1A", DyrRole::Exciter},   {"EXAC1", DyrRole::Exciter},   {"ESAC1A", DyrRole::Exciter},
      {"ESAC4A", DyrRole::Exciter},   {"ESST1A", DyrRole::Exciter},  {"ESST4B", DyrRole::Exciter},
      {"SCRX", DyrRole::Exciter},     {"EXPIC1", DyrRole::Exciter},  {"IEEET1", DyrRole::Exciter},
      {"HYGOV", DyrRole::Governor},   {"GAST", DyrRole::Governor},   {"GGOV1", DyrRole::Governor},
      {"TGOV3", DyrRole::Governor},   {"IEESGO", DyrRole::Governor}, {"PSS2A", DyrRole::Stabiliser},
      {"PSS2B", DyrRole::Stabiliser}, {"STAB1", DyrRole::Stabiliser}};
  const auto it = known.find(model);
  if (it == known.end()) return nullptr;
  return dyr_role_name(it->second);
}

const char* held_instead(const char* role) {
  const std::string r = role ? role : "";
  if (r == "exciter") return "it keeps a constant field voltage (held Efd)";
  if (r == "governor") return "it keeps a constant mechanical power (held Pm)";
  if (r == "stabiliser") return "its exciter gets no stabilising signal";
  if (r == "machine") return "it has no machine model (a dynamic run needs one)";
  return "the generator keeps held inputs for whatever this model drives";
}

}  // namespace

void read_psse_dyr(const std::string& path, ImportedNetwork& net,
                   const std::vector<DyrModel>& models) {
  std::ifstream in(path);
  if (!in) throw InputError({fmt::format("{}: cannot open", path)});
  const std::string file = std::filesystem::path(path).filename().string();
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
  }

  CaseSpec& spec = net.spec;
  net.generator_base.resize(spec.generators.size());
  net.generator_block_src.resize(spec.generators.size());
  ImportErrors errors;
  Diagnostics diag;  // the strict reader's errors on the values
  ReadContext ctx(diag);
  auto warn = [&](int ln, const std::string& what) {
    net.warnings.push_back(fmt::format("{}:{}: {}", path, ln, what));
  };
  std::map<std::string, std::size_t> gen_of;
  for (std::size_t k = 0; k < spec.generators.size(); ++k) gen_of[spec.generators[k].id] = k;
  std::map<std::string, double> kv_of;
  for (const auto& b : spec.buses) kv_of[b.id] = b.v_kv;
  std::map<std::string, const DyrModel*> model_of;
  for (const auto& m : models) model_of[m.model] = &m;
  // (generator, role) -> the record that set it, for "two exciters" errors.
  std::map<std::pair<std::size_t, DyrRole>, std::pair<std::string, int>> taken;
  const auto file_name = std::make_shared<const std::string>(path);

  for (const DyrRecord& r : split_records(lines)) {
    const auto where = [&] {
      return r.last_line > r.line ? fmt::format("{}:{}-{}", file, r.line, r.last_line)
                                  : fmt::format("{}:{}", file, r.line);
    };
    double busnum = 0;
    if (!as_number(r.tok[0].text, busnum) || r.tok[0].quoted) {
      warn(r.line, fmt::format("'{}' is not a dynamic model record (BUS 'MODEL' ID ...; ANDES "
                               "writes events such as Line 'Toggle' this way): skipped, give "
                               "events as disturbances in the case",
                               r.text));
      continue;
    }
    if (r.tok.size() < 3) {
      errors.add(path, r.line, "record", "a model record starts BUS 'MODEL' ID");
      continue;
    }
    if (busnum != std::floor(busnum) || busnum <= 0) {
      errors.add(path, r.line, "BUS", fmt::format("'{}' is not a bus number", r.tok[0].text));
      continue;
    }
    const std::string bus = std::to_string(static_cast<long>(busnum));
    const std::string model = upper_trim(r.tok[1].text);
    const std::string gen_id = bus + "_" + ident(r.tok[2].text);
    const auto mit = model_of.find(model);
    if (mit == model_of.end()) {
      const char* role = unsupported_role(model);
      warn(r.line, fmt::format("model {} ({}) of generator {} is not supported: not imported, "
                               "{}",
                               model, role ? role : "kind unknown", gen_id, held_instead(role)));
      continue;
    }
    const DyrModel& m = *mit->second;
    if (!kv_of.count(bus)) {
      errors.add(path, r.line, model, fmt::format("bus {} is not in the network", bus));
      continue;
    }
    const auto git = gen_of.find(gen_id);
    if (git == gen_of.end()) {
      errors.add(path, r.line, model,
                 fmt::format("bus {} has no in-service generator '{}' (generator {}) in the RAW "
                             "file",
                             bus, ident(r.tok[2].text), gen_id));
      continue;
    }
    const std::size_t k = git->second;
    GeneratorSpec& g = spec.generators[k];
    const std::size_t nvalues = r.tok.size() - 3;
    if (nvalues != m.fields.size()) {
      errors.add(path, r.line, model,
                 fmt::format("{} takes {} values after BUS 'MODEL' ID (ICONs then CONs), the "
                             "record has {}",
                             model, m.fields.size(), nvalues));
      continue;
    }
    auto [slot, fresh] = taken.try_emplace({k, m.role}, model, r.line);
    if (!fresh) {
      errors.add(path, r.line, model,
                 fmt::format("generator {} already has {} {} ({}:{}): one {} per generator", gen_id,
                             m.role == DyrRole::Exciter ? "an exciter"
                                                        : "a " + std::string(dyr_role_name(m.role)),
                             slot->second.first, file, slot->second.second, dyr_role_name(m.role)));
      continue;
    }

    // The record as a YAML map, every value at its place in the file.
    YNode node;
    node.kind = YNode::Kind::Map;
    node.file = file_name;
    node.line = r.line;
    node.col = r.tok[0].col;
    auto add = [&](const std::string& key, std::string value, const Token& at) {
      YNode kn, vn;
      kn.kind = vn.kind = YNode::Kind::Scalar;
      kn.scalar = key;
      vn.scalar = std::move(value);
      kn.file = vn.file = file_name;
      kn.line = vn.line = at.line;
      kn.col = vn.col = at.col;
      node.map.push_back(YEntry{std::move(kn), std::move(vn)});
    };
    bool bad_value = false;
    for (std::size_t i = 0; i < nvalues; ++i) {
      const Token& t = r.tok[3 + i];
      double x = 0;
      if (!as_number(t.text, x)) {
        errors.add(path, t.line, model,
                   fmt::format("value {} ('{}'{}) is not a number", i + 1, t.text,
                               m.fields[i].empty() ? "" : ", " + m.fields[i]));
        bad_value = true;
        continue;
      }
      if (m.fields[i].empty()) {
        if (x != 0)
          warn(t.line, fmt::format("{} value {} is {}, a value tcsim's {} does not use: ignored",
                                   model, i + 1, t.text, model));
        continue;
      }
      const bool integer = std::find(m.integer_keys.begin(), m.integer_keys.end(), m.fields[i]) !=
                           m.integer_keys.end();
      // An ICON written 1.0 is the integer 1; 1.5 stays as written, for the reader to reject.
      add(m.fields[i],
          integer && x == std::floor(x) ? std::to_string(static_cast<long>(x)) : t.text, t);
    }
    if (bad_value) continue;
    if (m.role == DyrRole::Machine) {
      const auto& base = net.generator_base[k];
      const double mbase = base.mbase_mva > 0 ? base.mbase_mva : spec.base.s_mva;
      add("S_mva", shortest(mbase), r.tok[0]);
      add("V_kv", shortest(kv_of[bus]), r.tok[0]);
      if (!m.zsorce_r_key.empty()) add(m.zsorce_r_key, shortest(base.zr_pu), r.tok[0]);
      if (!m.zsorce_x_key.empty()) add(m.zsorce_x_key, shortest(base.zx_pu), r.tok[0]);
    }
    m.read(g, node, ctx, fmt::format("generators[{}].{}", gen_id, m.block));
    net.generator_block_src[k].emplace_back(m.block, fmt::format("{}: {}", where(), r.text));
  }

  for (std::size_t k = 0; k < spec.generators.size(); ++k)
    if (!taken.count({k, DyrRole::Machine}))
      net.warnings.push_back(
          fmt::format("{}: generator {} has no machine model in this file: the case solves its "
                      "power flow, but a dynamic run (run, eig) stops with an error until it has "
                      "one",
                      path, spec.generators[k].id));

  try {
    diag.throw_if_any();
  } catch (const InputError& e) {
    errors.messages.insert(errors.messages.end(), e.messages().begin(), e.messages().end());
  }
  errors.throw_if_any();
  net.header.push_back(fmt::format(
      "Dynamic models from {} (PSS/E DYR): each block's comment is its record as read.", file));
}

ImportedNetwork import_psse(const std::string& raw, const std::vector<std::string>& dyrs) {
  ImportedNetwork net = read_psse_raw(raw);
  for (const auto& d : dyrs) read_psse_dyr(d, net);
  return net;
}

}  // namespace tcsim::io
