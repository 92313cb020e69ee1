#include "grid/sequence_network.hpp"

#include <Eigen/SparseLU>
#include <fmt/format.h>

#include <cmath>

namespace tcsim::grid {
namespace {

struct Builder {
  explicit Builder(int n) : n(n), to_ground(n, 0) {
    for (int i = 0; i < n; ++i) t.emplace_back(i, i, cplx{});  // every diagonal in the pattern
  }
  void branch(const Branch& b) {
    t.emplace_back(b.from, b.from, b.y_ff);
    t.emplace_back(b.from, b.to, b.y_ft);
    t.emplace_back(b.to, b.from, b.y_tf);
    t.emplace_back(b.to, b.to, b.y_tt);
  }
  void shunt(int bus, cplx y) {
    if (y == cplx{}) return;
    t.emplace_back(bus, bus, y);
    to_ground[bus] = 1;
  }
  SequenceNetwork done() {
    SequenceNetwork s;
    s.y = SparseYbus(n, n);
    s.y.setFromTriplets(t.begin(), t.end());
    s.y.makeCompressed();
    s.to_ground = std::move(to_ground);
    return s;
  }
  int n;
  std::vector<Eigen::Triplet<cplx>> t;
  std::vector<char> to_ground;
};

}  // namespace

SequenceNetwork negative_sequence_network(const Network& net, const Eigen::VectorXcd& v) {
  Builder b(static_cast<int>(net.buses.size()));
  for (Branch br : net.branches) {
    if (!br.in_service) continue;
    br.phase_rad = -br.phase_rad;  // negative sequence: the phase shift reverses
    update_primitives(br);
    b.branch(br);
    if (br.kind == Branch::Kind::Line && br.b_shunt != 0) b.to_ground[br.from] = b.to_ground[br.to] = 1;
  }
  for (const auto& g : net.generators)
    if (g.z2) b.shunt(g.bus, 1.0 / *g.z2);
  for (const auto& ld : net.loads) {
    const double vm2 = std::norm(v[ld.bus]);
    if (vm2 > 0) b.shunt(ld.bus, std::conj(ld.s) / vm2);
  }
  for (const auto& sh : net.shunts) b.shunt(sh.bus, sh.y);
  return b.done();
}

SequenceNetwork zero_sequence_network(const Network& net) {
  Builder b(static_cast<int>(net.buses.size()));
  for (const auto& br : net.branches) {
    if (!br.in_service) continue;
    if (br.kind != Branch::Kind::Transformer) {  // lines and TCSC modules
      Branch z = br;
      z.y_series = br.y0_series;
      z.b_shunt = br.b0_shunt;
      update_primitives(z);
      b.branch(z);
      if (br.b0_shunt != 0) b.to_ground[br.from] = b.to_ground[br.to] = 1;
      continue;
    }
    const bool gf = br.from_winding == Winding::GroundedWye, gt = br.to_winding == Winding::GroundedWye;
    const bool df = br.from_winding == Winding::Delta, dt = br.to_winding == Winding::Delta;
    Branch z = br;
    z.y_series = br.y0_series;
    z.phase_rad = 0.0;  // no phase-shifter action on the zero sequence
    update_primitives(z);
    if (gf && gt) {
      b.branch(z);  // both neutrals grounded: zero-sequence current passes through the leakage
    } else if (gf && dt) {
      b.shunt(br.from, z.y_ff);  // circulates in the delta: leakage to ground on the yn side
    } else if (df && gt) {
      b.shunt(br.to, z.y_tt);
    }  // ungrounded wye on either side, or d-d: open
  }
  for (const auto& g : net.generators)
    if (g.z0) b.shunt(g.bus, 1.0 / *g.z0);
  for (const auto& sh : net.shunts) b.shunt(sh.bus, sh.y0);
  return b.done();
}

std::optional<cplx> thevenin_impedance(const SequenceNetwork& seq, int bus) {
  const int n = static_cast<int>(seq.y.rows());
  if (bus < 0 || bus >= n) throw NetworkError(fmt::format("no bus index {} in the sequence network", bus));
  // The bus's island: buses reached through nonzero off-diagonal entries (series elements).
  std::vector<int> local(n, -1), island{bus};
  local[bus] = 0;
  bool grounded = false;
  for (std::size_t k = 0; k < island.size(); ++k) {
    const int i = island[k];
    grounded = grounded || seq.to_ground[i];
    for (SparseYbus::InnerIterator it(seq.y, i); it; ++it)  // column i; the pattern is symmetric
      if (it.row() != i && it.value() != cplx{} && local[it.row()] < 0) {
        local[it.row()] = static_cast<int>(island.size());
        island.push_back(static_cast<int>(it.row()));
      }
  }
  if (!grounded) return std::nullopt;
  const int m = static_cast<int>(island.size());
  std::vector<Eigen::Triplet<cplx>> t;
  for (int i : island)
    for (SparseYbus::InnerIterator it(seq.y, i); it; ++it)
      if (local[it.row()] >= 0) t.emplace_back(local[it.row()], local[i], it.value());
  SparseYbus ys(m, m);
  ys.setFromTriplets(t.begin(), t.end());
  ys.makeCompressed();
  Eigen::SparseLU<SparseYbus> lu;
  lu.compute(ys);
  if (lu.info() != Eigen::Success)
    throw NetworkError(fmt::format("sequence network singular at bus index {}", bus));
  Eigen::VectorXcd e = Eigen::VectorXcd::Zero(m);
  e[0] = 1.0;
  const Eigen::VectorXcd z = lu.solve(e);
  return z[0];
}

}  // namespace tcsim::grid
