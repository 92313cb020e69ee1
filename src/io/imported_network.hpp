// A network read from another program's file (MATPOWER today, PSS/E RAW next), on its way to an
// ordinary tcsim case file. Each importer fills the case's own spec structs (so the written file
// uses exactly the keys the loader reads) plus, per element, where it came from; one writer
// turns that into YAML. See docs/import.md.
#pragma once

#include <string>
#include <vector>

#include "io/case_spec.hpp"
#include "io/input_error.hpp"
#include "io/yaml_tree.hpp"

namespace tcsim::io {

struct ImportedNetwork {
  // name, description, base, buses, lines, transformers, shunts, loads, generators; nothing else
  // is written.
  CaseSpec spec;
  // Per element, in the order of the spec's lists: its source ("case9.m:23: <record as read>"),
  // written as the element's trailing comment.
  std::vector<std::string> bus_src, line_src, transformer_src, shunt_src, load_src, generator_src;
  std::vector<std::string> header;  // comment lines at the top of the file
  std::vector<std::string>
      dropped;  // records not written ("file:line: record (why)"), listed at the end
  std::vector<std::string> warnings;  // "file:line: what was not imported, and why"

  // Per generator, in the order of spec.generators: the RAW machine data the dynamic models of a
  // DYR file refer to (PSS/E: MBASE, and the source impedance ZSORCE = ZR + j ZX on MBASE).
  struct MachineBase {
    double mbase_mva = 0;
    double zr_pu = 0, zx_pu = 1;
  };
  std::vector<MachineBase> generator_base;
  // Per generator: its dynamic-model blocks' sources (block key -> "file.dyr:12-14: record"),
  // written as the trailing comment of the block; a generator with blocks is written as a block
  // mapping, one key per line.
  std::vector<std::vector<std::pair<std::string, std::string>>> generator_block_src;
};

// An importer's errors, each "file:line: field: what is wrong" (a record has a line, not a
// column), collected so one round trip fixes a file, then thrown as one InputError.
struct ImportErrors {
  std::vector<std::string> messages;
  void add(const std::string& file, int line, const std::string& field, const std::string& what);
  void throw_if_any() const {
    if (!messages.empty()) throw InputError(messages);
  }
};

// The case file text: header comments, name, description, base and one flow mapping per element
// with its non-default keys (a bus's v_kv always), followed by its source comment; the records not
// written are listed in comments at the end.
std::string write_case_yaml(const ImportedNetwork& net);

// That text with the tree parse_yaml(text, file) gives for it (kinds, scalars, quoting, lines
// and columns), built as the text is written: an in-memory import (`extends: [FILE.raw]`) need
// not parse its own output (yaml-cpp's parse was 7 % of the NPCC fault run). The tree is Null
// where the text holds what it would not reproduce (control or non-ASCII bytes in a text, a
// line break in a comment) or passes the parser's limits: parse `text` then.
struct ImportedCase {
  std::string text;
  YNode tree;
};
ImportedCase imported_case(const ImportedNetwork& net, const std::string& file);

}  // namespace tcsim::io
