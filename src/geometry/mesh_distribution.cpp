#include "geometry/mesh_distribution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>

#include "geometry/channel.hpp"  // GeometryError
#include "geometry/mesh_dummies.hpp"

namespace eisph {
namespace {

using P = std::array<double, 2>;

P sub(P a, P b) { return {a[0] - b[0], a[1] - b[1]}; }
P add(P a, P b) { return {a[0] + b[0], a[1] + b[1]}; }
double dot(P a, P b) { return a[0] * b[0] + a[1] * b[1]; }
double cross(P a, P b) { return a[0] * b[1] - a[1] * b[0]; }
double norm(P a) { return std::hypot(a[0], a[1]); }
P unit(P a) {
  const double l = norm(a);
  return {a[0] / l, a[1] / l};
}

std::string at(P p) { return fmt::format("({:.6g}, {:.6g})", p[0], p[1]); }

std::uint64_t edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

// A mesh edge: how many triangles use it, the third node of one of them, and
// (boundary edges) its physical group.
struct EdgeUse {
  int a = 0, b = 0;
  int triangles = 0;
  int third = -1;
  int group = -1;  // index into mesh.group_names
};

// A node's two boundary edges.
struct BoundaryNode {
  int prev = -1, next = -1;      // the neighbouring boundary nodes
  int prev_edge = -1, next_edge = -1;  // their edges (indices into the edge list)
  int edges = 0;
};

class Builder {
 public:
  Builder(const TriangleMesh& mesh, const MeshGeometry& spec) : m_(mesh), spec_(spec) {}

  MeshDistribution build() {
    if (m_.group_names.empty())
      fail("no physical curve groups: name the boundary curves, e.g. Physical Curve(\"wall\") = {1, 2, 3};");
    match_groups();
    collect_edges();
    boundary_topology();
    local_spacing();
    check_spacing_ratio();
    return assemble();
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw GeometryError("mesh: " + m_.file + ": " + message); }

  P x(int node) const { return m_.node[static_cast<std::size_t>(node)]; }

  // Every [[mesh.boundary]] names a physical curve group of the mesh, and every
  // group has its [[mesh.boundary]].
  void match_groups() {
    group_spec_.assign(m_.group_names.size(), -1);
    for (std::size_t i = 0; i < spec_.boundaries.size(); ++i) {
      const auto& name = spec_.boundaries[i].group;
      const auto it = std::find(m_.group_names.begin(), m_.group_names.end(), name);
      if (it == m_.group_names.end())
        fail(fmt::format("[[mesh.boundary]] group \"{}\" is not a physical curve group of the mesh (its groups: {})", name,
                         fmt::join(m_.group_names, ", ")));
      group_spec_[static_cast<std::size_t>(it - m_.group_names.begin())] = static_cast<int>(i);
    }
    for (std::size_t g = 0; g < m_.group_names.size(); ++g)
      if (group_spec_[g] < 0)
        fail(fmt::format("the physical curve group \"{}\" has no [[mesh.boundary]] (give it a type: wall, inlet or outlet)",
                         m_.group_names[g]));
  }

  // The triangles' edges; the physical groups' line elements on them.
  void collect_edges() {
    used_.assign(m_.node.size(), false);
    area_.assign(m_.node.size(), 0.0);
    for (const auto& t : m_.triangle) {
      const double area = 0.5 * cross(sub(x(t[1]), x(t[0])), sub(x(t[2]), x(t[0])));
      if (!(std::abs(area) > 0)) fail("a degenerate triangle (zero area) at " + at(x(t[0])));
      for (int k = 0; k < 3; ++k) {
        const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
        const int c = t[static_cast<std::size_t>((k + 2) % 3)];
        used_[static_cast<std::size_t>(a)] = true;
        area_[static_cast<std::size_t>(a)] += std::abs(area) / 3.0;  // dual area
        const auto [it, added] = edge_index_.try_emplace(edge_key(a, b), static_cast<int>(edges_.size()));
        if (added) edges_.push_back({a, b, 0, c, -1});
        ++edges_[static_cast<std::size_t>(it->second)].triangles;
      }
    }
    for (std::size_t k = 0; k < m_.edge.size(); ++k) {
      const auto [a, b] = m_.edge[k];
      const auto it = edge_index_.find(edge_key(a, b));
      const std::string name = m_.group_names[static_cast<std::size_t>(m_.edge_group[k])];
      if (it == edge_index_.end())
        fail(fmt::format("group \"{}\" has an edge {}-{} that is not a side of any triangle", name, at(x(a)), at(x(b))));
      EdgeUse& e = edges_[static_cast<std::size_t>(it->second)];
      if (e.triangles != 1)
        fail(fmt::format("group \"{}\" has an edge {}-{} inside the fluid: physical curves must be on the boundary", name,
                         at(x(a)), at(x(b))));
      if (e.group >= 0 && e.group != m_.edge_group[k])
        fail(fmt::format("the edge {}-{} is in two groups, \"{}\" and \"{}\"", at(x(a)), at(x(b)),
                         m_.group_names[static_cast<std::size_t>(e.group)], name));
      e.group = m_.edge_group[k];
    }
  }

  // Boundary edges (one triangle) all tagged; each boundary node on exactly two.
  void boundary_topology() {
    node_.assign(m_.node.size(), {});
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      const EdgeUse& e = edges_[k];
      if (e.triangles != 1) continue;
      if (e.group < 0) untagged(e);
      for (const auto& [self, other] : {std::pair{e.a, e.b}, std::pair{e.b, e.a}}) {
        BoundaryNode& n = node_[static_cast<std::size_t>(self)];
        if (n.edges == 0) {
          n.prev = other;
          n.prev_edge = static_cast<int>(k);
        } else {
          n.next = other;
          n.next_edge = static_cast<int>(k);
        }
        ++n.edges;
      }
    }
    for (std::size_t a = 0; a < node_.size(); ++a)
      if (node_[a].edges != 0 && node_[a].edges != 2)
        fail(fmt::format("the boundary is not a set of simple closed curves at {}: {} boundary edges meet there",
                         at(x(static_cast<int>(a))), node_[a].edges));
  }

  [[noreturn]] void untagged(const EdgeUse& e) const {
    for (std::size_t c = 0; c < m_.untagged_curves.size(); ++c) {
      const int node = m_.untagged_nodes[c];
      // The curve through this edge: one of its nodes is on an untagged boundary edge.
      for (const EdgeUse& other : edges_) {
        if (other.triangles != 1 || other.group >= 0 || (other.a != node && other.b != node)) continue;
        fail(fmt::format("untagged boundary: curve {} (through {}) is on the boundary but in no physical curve group",
                         m_.untagged_curves[c], at(x(node))));
      }
    }
    fail(fmt::format("untagged boundary: the boundary edge {}-{} is in no physical curve group", at(x(e.a)), at(x(e.b))));
  }

  // s_a = the mean length of the mesh edges at a.
  void local_spacing() {
    std::vector<double> sum(m_.node.size(), 0.0);
    std::vector<int> count(m_.node.size(), 0);
    for (const EdgeUse& e : edges_) {
      const double l = norm(sub(x(e.b), x(e.a)));
      for (const int a : {e.a, e.b}) {
        sum[static_cast<std::size_t>(a)] += l;
        ++count[static_cast<std::size_t>(a)];
      }
    }
    spacing_.assign(m_.node.size(), 0.0);
    for (std::size_t a = 0; a < sum.size(); ++a)
      if (count[a] > 0) spacing_[a] = sum[a] / count[a];
  }

  void check_spacing_ratio() const {
    double worst = 1.0;
    const EdgeUse* where = nullptr;
    for (const EdgeUse& e : edges_) {
      const double sa = spacing_[static_cast<std::size_t>(e.a)], sb = spacing_[static_cast<std::size_t>(e.b)];
      const double ratio = std::max(sa, sb) / std::min(sa, sb);
      if (ratio > worst) {
        worst = ratio;
        where = &e;
      }
    }
    if (where != nullptr && worst > max_spacing_ratio)
      fail(fmt::format("the local spacing jumps by a factor {:.3g} (more than {:.3g}) between {} (spacing {:.4g}) and {} "
                       "(spacing {:.4g}): the kernel support 1.5 (s_a + s_b) cannot follow it; grade the mesh size more gently",
                       worst, max_spacing_ratio, at(x(where->a)), spacing_[static_cast<std::size_t>(where->a)], at(x(where->b)),
                       spacing_[static_cast<std::size_t>(where->b)]));
  }

  // Inlet flux (geometry/channel.cpp explains it): the inlet particles'
  // sum (u . n) ds is the trapezoid rule over the group's edges, whose end
  // nodes at the corners are wall nodes; with flux = "exact" the inlet's
  // (u, v) are scaled so that it equals the profile's flux over the group's
  // edges (Simpson on each edge), a scale outside [0.5, 2] left at 1.
  void scale_inlet_fluxes(ParticleSet& particles) const {
    for (std::size_t b = 0; b < spec_.boundaries.size(); ++b) {
      const MeshBoundary& spec = spec_.boundaries[b];
      if (spec.kind != MeshBoundaryKind::inlet || spec.inlet_flux != InletFlux::exact) continue;
      const auto normal_speed = [&](P at, P n) { return spec.inlet_u(at[1]) * n[0] + (spec.inlet_v ? spec.inlet_v(at[1]) : 0.0) * n[1]; };
      double exact = 0;
      for (std::size_t k = 0; k < edges_.size(); ++k) {
        const EdgeUse& e = edges_[k];
        if (e.triangles != 1 || e.group < 0 || group_spec_[static_cast<std::size_t>(e.group)] != static_cast<int>(b)) continue;
        const P n = edge_normal(static_cast<int>(k)), xa = x(e.a), xb = x(e.b);
        const P mid{0.5 * (xa[0] + xb[0]), 0.5 * (xa[1] + xb[1])};
        exact += norm(sub(xb, xa)) / 6 * (normal_speed(xa, n) + 4 * normal_speed(mid, n) + normal_speed(xb, n));
      }
      const int group = particles.group_index(spec.group);
      double nodal = 0;
      for (std::size_t a = 0; a < particles.size(); ++a)
        if (particles.kind[a] == ParticleKind::inlet && particles.group[a] == group)
          nodal += (particles.prescribed_u[a] * particles.normal_x[a] + particles.prescribed_v[a] * particles.normal_y[a]) *
                   particles.ds[a];
      if (nodal == 0 || !(exact / nodal >= 0.5 && exact / nodal <= 2.0)) continue;
      for (std::size_t a = 0; a < particles.size(); ++a)
        if (particles.kind[a] == ParticleKind::inlet && particles.group[a] == group) {
          particles.prescribed_u[a] *= exact / nodal;
          particles.prescribed_v[a] *= exact / nodal;
        }
    }
  }

  // The unit normal of boundary edge k into the fluid (towards its triangle's third node).
  P edge_normal(int k) const {
    const EdgeUse& e = edges_[static_cast<std::size_t>(k)];
    const P t = sub(x(e.b), x(e.a));
    P n = unit(P{-t[1], t[0]});
    if (dot(n, sub(x(e.third), x(e.a))) < 0) n = {-n[0], -n[1]};
    return n;
  }

  // The [[mesh.boundary]] that owns a node between the groups of its two
  // edges (the rule in mesh_distribution.hpp).
  int owner(const BoundaryNode& n) const {
    const int a = group_spec_[static_cast<std::size_t>(edges_[static_cast<std::size_t>(n.prev_edge)].group)];
    const int b = group_spec_[static_cast<std::size_t>(edges_[static_cast<std::size_t>(n.next_edge)].group)];
    if (a == b) return a;
    const MeshBoundary& ba = spec_.boundaries[static_cast<std::size_t>(a)];
    const MeshBoundary& bb = spec_.boundaries[static_cast<std::size_t>(b)];
    const bool wall_a = ba.kind == MeshBoundaryKind::wall, wall_b = bb.kind == MeshBoundaryKind::wall;
    if (wall_a != wall_b) return wall_a ? a : b;
    if (wall_a) {
      const double speed_a = std::hypot(ba.u, ba.v), speed_b = std::hypot(bb.u, bb.v);
      if (speed_a != speed_b) return speed_a < speed_b ? a : b;
    }
    return std::min(a, b);
  }

  MeshDistribution assemble() {
    MeshDistribution out;
    ParticleSet& particles = out.particles;
    for (const MeshBoundary& b : spec_.boundaries) particles.group_index(b.group);

    // Fluid: the interior nodes of the triangles.
    for (std::size_t a = 0; a < m_.node.size(); ++a)
      if (used_[a] && node_[a].edges == 0) {
        particles.add(m_.node[a][0], m_.node[a][1], area_[a], ParticleKind::fluid);
        particles.spacing.push_back(spacing_[a]);
      }

    // Boundary-type particles, with what their dummies need.
    std::vector<DummySource> sources;
    std::vector<std::array<double, 4>> boundary_edges;
    for (const EdgeUse& e : edges_)
      if (e.triangles == 1) boundary_edges.push_back({x(e.a)[0], x(e.a)[1], x(e.b)[0], x(e.b)[1]});
    out.domain = MeshDomain(std::move(boundary_edges));
    for (std::size_t a = 0; a < m_.node.size(); ++a) {
      const BoundaryNode& n = node_[a];
      if (n.edges == 0) continue;
      const P xa = m_.node[a], xp = x(n.prev), xn = x(n.next);
      const P n1 = edge_normal(n.prev_edge), n2 = edge_normal(n.next_edge);
      const P sum = add(n1, n2);
      if (norm(sum) < 1e-6) fail("the boundary folds back on itself (a cusp) at " + at(xa));
      // n_a = perp(x_next - x_prev), turned into the fluid.
      const P t = sub(xn, xp);
      P normal = unit(P{-t[1], t[0]});
      if (dot(normal, sum) < 0) normal = {-normal[0], -normal[1]};
      const double ds = 0.5 * (norm(sub(xa, xp)) + norm(sub(xn, xa)));
      const int b = owner(n);
      const MeshBoundary& spec = spec_.boundaries[static_cast<std::size_t>(b)];
      const ParticleKind kind = spec.kind == MeshBoundaryKind::inlet    ? ParticleKind::inlet
                                : spec.kind == MeshBoundaryKind::outlet ? ParticleKind::outlet
                                                                        : ParticleKind::boundary;
      const auto i = static_cast<std::size_t>(particles.add(xa[0], xa[1], area_[a], kind));
      particles.spacing.push_back(spacing_[a]);
      if (kind == ParticleKind::inlet) {
        particles.prescribed_u[i] = spec.inlet_u(xa[1]);
        particles.prescribed_v[i] = spec.inlet_v ? spec.inlet_v(xa[1]) : 0.0;
      } else if (kind == ParticleKind::outlet) {
        particles.prescribed_p[i] = spec.pressure;
      } else {
        particles.prescribed_u[i] = spec.u;
        particles.prescribed_v[i] = spec.v;
      }
      particles.normal_x[i] = normal[0];
      particles.normal_y[i] = normal[1];
      particles.ds[i] = ds;
      particles.group[i] = particles.group_index(spec.group);
      // Which way the boundary turns at a: convex (fluid angle < 180 degrees)
      // when the next edge leaves along the previous edge's inward normal.
      sources.push_back({static_cast<int>(i), xa, normal, n1, n2, spacing_[a], ds, dot(n1, sub(xn, xa)) > 0});
    }

    scale_inlet_fluxes(particles);
    add_dummies(particles, out.domain, sources, spec_.dummy_layers);
    particles.dx = *std::min_element(particles.spacing.begin(), particles.spacing.end());

    // Bodies: centroid of the group's nodes and the mean distance to it.
    for (const MeshBoundary& b : spec_.boundaries) {
      if (!b.body) continue;
      const int g = particles.group_index(b.group);
      CircleBody body;
      body.name = b.group;
      body.u = b.u;
      body.v = b.v;
      std::vector<std::size_t> members;
      for (std::size_t a = 0; a < particles.size(); ++a)
        if (particles.group[a] == g && on_boundary(particles.kind[a])) members.push_back(a);
      for (const std::size_t a : members) {
        body.x += particles.x[a] / static_cast<double>(members.size());
        body.y += particles.y[a] / static_cast<double>(members.size());
      }
      for (const std::size_t a : members)
        body.radius += std::hypot(particles.x[a] - body.x, particles.y[a] - body.y) / static_cast<double>(members.size());
      out.bodies.push_back(body);
    }
    return out;
  }

  const TriangleMesh& m_;
  const MeshGeometry& spec_;
  std::vector<int> group_spec_;  // mesh group -> its [[mesh.boundary]]
  std::vector<EdgeUse> edges_;
  std::unordered_map<std::uint64_t, int> edge_index_;
  std::vector<bool> used_;       // node of a triangle
  std::vector<double> area_;     // dual area
  std::vector<BoundaryNode> node_;
  std::vector<double> spacing_;
};

}  // namespace

MeshDistribution make_mesh_distribution(const TriangleMesh& mesh, const MeshGeometry& spec) {
  return Builder(mesh, spec).build();
}

MeshDistribution make_mesh_distribution(const MeshGeometry& spec) {
  return make_mesh_distribution(read_triangle_mesh(spec.resolved.empty() ? spec.file : spec.resolved), spec);
}

}  // namespace eisph
