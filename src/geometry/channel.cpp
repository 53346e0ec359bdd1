#include "geometry/channel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include "neighbours/point_grid.hpp"

namespace eisph {
namespace {

constexpr double pi = 3.14159265358979323846;

Point add(Point a, Point b) { return {a[0] + b[0], a[1] + b[1]}; }
Point sub(Point a, Point b) { return {a[0] - b[0], a[1] - b[1]}; }
Point scale(double s, Point a) { return {s * a[0], s * a[1]}; }
double dot(Point a, Point b) { return a[0] * b[0] + a[1] * b[1]; }
double cross(Point a, Point b) { return a[0] * b[1] - a[1] * b[0]; }
double norm(Point a) { return std::hypot(a[0], a[1]); }

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

[[noreturn]] void fail(const std::string& message) { throw GeometryError("geometry: " + message); }

double segment_distance(Point p, Point a, Point b) {
  const Point ab = sub(b, a), ap = sub(p, a);
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(ap, ab) / l2, 0.0, 1.0) : 0.0;
  return norm(sub(ap, scale(t, ab)));
}

// A lower or upper wall curve with the queries the generator needs: its y at
// x for the inside test, and the distance of a point to it. An expression is
// sampled finely (samples_per_dx per dx) to find the nearest piece, then the
// distance is refined on the expression itself; a polyline is exact.
class Curve {
 public:
  static constexpr int samples_per_dx = 64;

  Curve(const ChannelWall& wall, bool lower, const ChannelGeometry& g, double period)
      : shape_(wall.shape), lower_(lower), x0_(g.x_min), x1_(g.x_max), period_(period), dx_(g.dx) {
    const std::string name = "the " + wall.name + " wall";
    std::vector<Point> base;
    if (shape_.is_polyline()) {
      base = shape_.points;
      for (std::size_t k = 1; k < base.size(); ++k)
        if (base[k][0] < base[k - 1][0]) fail(name + " polyline's x decreases at point " + std::to_string(k));
      if (base.size() < 2) fail(name + " polyline needs at least two points");
      const double tol = 1e-9 * dx_;
      if (std::abs(base.front()[0] - x0_) > tol || std::abs(base.back()[0] - x1_) > tol)
        fail(name + " polyline runs from x = " + num(base.front()[0]) + " to " + num(base.back()[0]) +
             ", not from x_min = " + num(x0_) + " to x_max = " + num(x1_));
      base.front()[0] = x0_;
      base.back()[0] = x1_;
    } else {
      if (!shape_.y_of_x) fail(name + " has neither an expression nor points");
      const auto m = std::max<long>(16, std::lround(std::ceil(samples_per_dx * (x1_ - x0_) / dx_)));
      base.reserve(static_cast<std::size_t>(m + 1));
      for (long k = 0; k <= m; ++k) {
        const double x = k == m ? x1_ : x0_ + (x1_ - x0_) * static_cast<double>(k) / static_cast<double>(m);
        base.push_back({x, shape_.y_of_x(x)});
      }
    }
    for (const Point& q : base)
      if (!std::isfinite(q[1])) fail(name + " is not finite at x = " + num(q[0]));
    min_y_ = max_y_ = base.front()[1];
    for (const Point& q : base) {
      min_y_ = std::min(min_y_, q[1]);
      max_y_ = std::max(max_y_, q[1]);
    }
    start_ = base.front();
    end_ = base.back();
    if (period_ > 0) {
      if (std::abs(start_[1] - end_[1]) > 1e-9 * dx_)
        fail(name + " is not periodic: y = " + num(start_[1]) + " at x_min, " + num(end_[1]) + " at x_max");
      // Images one period to either side, so that distances see across the ends.
      for (std::size_t k = 0; k + 1 < base.size(); ++k) fine_.push_back({base[k][0] - period_, base[k][1]});
      fine_.insert(fine_.end(), base.begin(), base.end());
      for (std::size_t k = 1; k < base.size(); ++k) fine_.push_back({base[k][0] + period_, base[k][1]});
    } else {
      fine_ = std::move(base);
    }
  }

  Point start() const { return start_; }
  Point end() const { return end_; }
  double min_y() const { return min_y_; }
  double max_y() const { return max_y_; }

  // The wall's y at x (x in [x_min, x_max]); on a vertical polyline segment,
  // its fluid end (the top for the lower wall, the bottom for the upper).
  double y_at(double x) const {
    if (!shape_.is_polyline()) return f(x);
    const double tol = 1e-9 * dx_;
    const auto it = std::lower_bound(fine_.begin(), fine_.end(), x - tol,
                                     [](const Point& q, double v) { return q[0] < v; });
    std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - fine_.begin() - 1, 0));
    bool found = false;
    double y = 0;
    for (; i + 1 < fine_.size() && fine_[i][0] <= x + tol; ++i) {
      const Point a = fine_[i], b = fine_[i + 1];
      if (x < a[0] - tol || x > b[0] + tol) continue;
      const double w = b[0] - a[0];
      double ys[2] = {a[1], b[1]};
      int count = 2;
      if (w > tol) {
        ys[0] = a[1] + (b[1] - a[1]) * std::clamp((x - a[0]) / w, 0.0, 1.0);
        count = 1;
      }
      for (int k = 0; k < count; ++k) {
        y = !found ? ys[k] : lower_ ? std::max(y, ys[k]) : std::min(y, ys[k]);
        found = true;
      }
    }
    if (!found) y = x <= fine_.front()[0] ? fine_.front()[1] : fine_.back()[1];
    return y;
  }

  // min(distance from p to the curve, cap).
  double distance(Point p, double cap) const {
    const double xc = std::clamp(p[0], fine_.front()[0], fine_.back()[0]);
    const double d0 = std::min(cap, std::abs(p[0] - xc) + std::abs(p[1] - y_at(xc)));
    const auto it = std::lower_bound(fine_.begin(), fine_.end(), p[0] - d0,
                                     [](const Point& q, double v) { return q[0] < v; });
    std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - fine_.begin() - 1, 0));
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_i = i;
    for (; i + 1 < fine_.size() && fine_[i][0] <= p[0] + d0; ++i) {
      const double d = segment_distance(p, fine_[i], fine_[i + 1]);
      if (d < best) {
        best = d;
        best_i = i;
      }
    }
    if (!shape_.is_polyline() && best < cap) best = refine(p, best_i);
    return std::min(best, cap);
  }

 private:
  double wrap(double x) const {
    if (period_ <= 0) return x;
    return x0_ + (x - x0_) - period_ * std::floor((x - x0_) / period_);
  }
  double f(double x) const { return shape_.y_of_x(wrap(x)); }

  // The distance to the expression itself near fine segment i: golden-section
  // search over the neighbouring samples.
  double refine(Point p, std::size_t i) const {
    const std::size_t lo = i > 0 ? i - 1 : 0, hi = std::min(i + 2, fine_.size() - 1);
    const auto g = [&](double x) {
      const double ddx = x - p[0], ddy = f(x) - p[1];
      return ddx * ddx + ddy * ddy;
    };
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = lo; k <= hi; ++k) best = std::min(best, g(fine_[k][0]));
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = fine_[lo][0], b = fine_[hi][0];
    double c = b - r * (b - a), d = a + r * (b - a), gc = g(c), gd = g(d);
    for (int it = 0; it < 80 && b - a > 1e-15 * dx_; ++it) {
      if (gc < gd) {
        b = d;
        d = c;
        gd = gc;
        c = b - r * (b - a);
        gc = g(c);
      } else {
        a = c;
        c = d;
        gc = gd;
        d = a + r * (b - a);
        gd = g(d);
      }
    }
    best = std::min({best, gc, gd});
    return std::sqrt(best);
  }

  WallCurve shape_;
  bool lower_;
  double x0_, x1_, period_, dx_;
  std::vector<Point> fine_;
  Point start_{}, end_{};
  double min_y_ = 0, max_y_ = 0;
};

// Who a boundary piece belongs to, and what its interior particles carry.
struct Owner {
  int group = -1;
  ParticleKind kind = ParticleKind::boundary;
  double u = 0, v = 0, p = 0;
  const ChannelEnd* end = nullptr;     // an end piece
  const CircleBody* body = nullptr;    // a body
};

// One boundary piece: n + 1 points at equal arc spacing ds, from start to end.
struct Piece {
  std::vector<Point> pts, nrm;  // positions, unit normals into the fluid
  double ds = 0;
  bool straight = false;  // a segment: constant normal, so every dummy layer is spaced ds too
  int owner = 0;

  std::size_t intervals() const { return pts.size() - 1; }
  void reverse() {
    std::reverse(pts.begin(), pts.end());
    std::reverse(nrm.begin(), nrm.end());
  }
  // Spacing of layer l of the dummies between points k and k2 (adjacent).
  double layer_gap(std::size_t k, std::size_t k2, double depth) const {
    if (straight) return ds;
    return norm(sub(sub(pts[k], scale(depth, nrm[k])), sub(pts[k2], scale(depth, nrm[k2]))));
  }
};

int intervals_for(double length, double dx) {
  return std::max(1, static_cast<int>(std::lround(length / dx)));
}

Piece segment_piece(Point a, Point b, Point normal, double dx, int owner) {
  Piece piece;
  const double length = norm(sub(b, a));
  const int n = intervals_for(length, dx);
  piece.ds = length / n;
  piece.straight = true;
  piece.owner = owner;
  for (int k = 0; k <= n; ++k) {
    piece.pts.push_back(k == n ? b : add(a, scale(static_cast<double>(k) / n, sub(b, a))));
    piece.nrm.push_back(normal);
  }
  return piece;
}

// The piece of an expression wall between xa and xb, at equal arc spacing.
Piece expression_piece(const ScalarFunction& f, double xa, double xb, bool lower, double dx, int owner) {
  const auto m = std::max<long>(16, std::lround(std::ceil(Curve::samples_per_dx * (xb - xa) / dx)));
  std::vector<double> xs, ys, s;
  for (long k = 0; k <= m; ++k) {
    xs.push_back(k == m ? xb : xa + (xb - xa) * static_cast<double>(k) / static_cast<double>(m));
    ys.push_back(f(xs.back()));
    s.push_back(k == 0 ? 0.0 : s.back() + std::hypot(xs[xs.size() - 1] - xs[xs.size() - 2], ys[ys.size() - 1] - ys[ys.size() - 2]));
  }
  if (std::all_of(ys.begin(), ys.end(), [&](double y) { return y == ys.front(); })) {
    const Point normal = lower ? Point{0.0, 1.0} : Point{0.0, -1.0};
    return segment_piece({xa, ys.front()}, {xb, ys.front()}, normal, dx, owner);
  }
  Piece piece;
  piece.owner = owner;
  const int n = intervals_for(s.back(), dx);
  piece.ds = s.back() / n;
  const double h = 1e-4 * dx;
  std::size_t j = 0;
  for (int k = 0; k <= n; ++k) {
    double x = xa;
    if (k == n) {
      x = xb;
    } else if (k > 0) {
      const double target = k * piece.ds;
      while (j + 2 < s.size() && s[j + 1] <= target) ++j;
      const double w = s[j + 1] - s[j];
      x = xs[j] + (w > 0 ? (target - s[j]) / w : 0.0) * (xs[j + 1] - xs[j]);
    }
    // Slope: one-sided at the piece's ends (a break may be a kink), else central.
    double slope;
    if (k == 0)
      slope = (-3 * f(x) + 4 * f(x + h) - f(x + 2 * h)) / (2 * h);
    else if (k == n)
      slope = (3 * f(x) - 4 * f(x - h) + f(x - 2 * h)) / (2 * h);
    else
      slope = (f(x + h) - f(x - h)) / (2 * h);
    const double l = std::hypot(1.0, slope);
    piece.pts.push_back({x, f(x)});
    piece.nrm.push_back(lower ? Point{-slope / l, 1.0 / l} : Point{slope / l, -1.0 / l});
  }
  return piece;
}

// The pieces of a wall from x_min to x_max, left to right.
std::vector<Piece> wall_pieces(const ChannelWall& wall, bool lower, const ChannelGeometry& g, int owner) {
  std::vector<Piece> pieces;
  if (wall.shape.is_polyline()) {
    std::vector<Point> pts = wall.shape.points;
    pts.front()[0] = g.x_min;
    pts.back()[0] = g.x_max;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const Point t = sub(pts[k + 1], pts[k]);
      const double l = norm(t);
      if (l <= 1e-9 * g.dx) continue;
      const Point normal = lower ? Point{-t[1] / l, t[0] / l} : Point{t[1] / l, -t[0] / l};
      pieces.push_back(segment_piece(pts[k], pts[k + 1], normal, g.dx, owner));
    }
  } else {
    std::vector<double> knots{g.x_min};
    std::vector<double> breaks = wall.shape.breaks;
    std::sort(breaks.begin(), breaks.end());
    for (const double b : breaks)
      if (b > knots.back() + 1e-9 * g.dx && b < g.x_max - 1e-9 * g.dx) knots.push_back(b);
    knots.push_back(g.x_max);
    for (std::size_t k = 0; k + 1 < knots.size(); ++k)
      pieces.push_back(expression_piece(wall.shape.y_of_x, knots[k], knots[k + 1], lower, g.dx, owner));
  }
  if (pieces.empty()) fail("the " + wall.name + " wall has zero length");
  return pieces;
}

Piece circle_piece(const CircleBody& body, double dx, int owner) {
  Piece piece;
  piece.owner = owner;
  const int n = std::max(3, static_cast<int>(std::lround(2 * pi * body.radius / dx)));
  piece.ds = 2 * pi * body.radius / n;
  for (int k = 0; k <= n; ++k) {
    const double theta = pi + 2 * pi * (k == n ? 0 : k) / n;
    const Point e{std::cos(theta), std::sin(theta)};
    piece.pts.push_back({body.x + body.radius * e[0], body.y + body.radius * e[1]});
    piece.nrm.push_back(e);
  }
  return piece;
}

// A boundary-type particle before it is added, with its dummies.
struct Node {
  Point x{}, n{};
  double ds = 0;
  int owner = 0;
  ParticleKind kind = ParticleKind::boundary;
  double u = 0, v = 0, p = 0;
};
struct Candidate {
  Point x{};
  double volume = 0;
  int node = 0;
  int layer = 0;
};

}  // namespace

ParticleSet make_channel(const ChannelGeometry& g) {
  const double dx = g.dx;
  if (!(dx > 0) || !std::isfinite(dx)) fail("dx = " + num(dx) + " must be positive");
  if (!(g.x_max > g.x_min)) fail("x_max = " + num(g.x_max) + " must exceed x_min = " + num(g.x_min));
  if (g.dummy_layers < 0) fail("dummy_layers = " + std::to_string(g.dummy_layers) + " must not be negative");
  if (!(g.wall_clearance >= 0)) fail("wall_clearance = " + num(g.wall_clearance) + " must not be negative");
  const bool left_periodic = g.left.kind == EndKind::periodic, right_periodic = g.right.kind == EndKind::periodic;
  if (left_periodic != right_periodic)
    fail("the " + std::string(left_periodic ? g.left.name : g.right.name) + " end is periodic but the " +
         (left_periodic ? g.right.name : g.left.name) + " end is not");
  const bool periodic = left_periodic;
  const double length = g.x_max - g.x_min;
  long columns = 0;
  if (periodic) {
    const double ratio = length / dx;
    columns = std::lround(ratio);
    if (std::abs(ratio - static_cast<double>(columns)) > 1e-6 || columns < 1)
      fail("periodic channel length " + num(length) + " is not a multiple of dx = " + num(dx));
  }
  for (const ChannelEnd* e : {&g.left, &g.right})
    if (e->kind == EndKind::inlet && !e->inlet_u) fail("the " + e->name + " inlet has no velocity profile u(y)");
  const double period = periodic ? length : 0.0;
  const Curve lower(g.lower, true, g, period), upper(g.upper, false, g, period);
  const double tol = 1e-9 * dx;

  // The upper wall must stay above the lower one.
  {
    const long n = std::lround(std::ceil(Curve::samples_per_dx * length / dx));
    for (long k = 0; k <= n; ++k) {
      const double x = k == n ? g.x_max : g.x_min + length * static_cast<double>(k) / static_cast<double>(n);
      if (upper.y_at(x) <= lower.y_at(x) + tol)
        fail("the " + g.upper.name + " wall is not above the " + g.lower.name + " wall at x = " + num(x));
    }
  }

  // Bodies: inside the fluid, clear of the walls, the ends and each other.
  for (std::size_t b = 0; b < g.bodies.size(); ++b) {
    const CircleBody& body = g.bodies[b];
    const std::string name = "body '" + body.name + "'";
    if (!(body.radius > 0)) fail(name + " has radius " + num(body.radius));
    if (body.x - body.radius <= g.x_min || body.x + body.radius >= g.x_max)
      fail(name + (periodic ? " crosses the periodic ends" : " overlaps the " +
                   (body.x - body.radius <= g.x_min ? g.left.name : g.right.name) + " end"));
    const Point c{body.x, body.y};
    if (body.y <= lower.y_at(body.x) || lower.distance(c, 2 * body.radius) <= body.radius)
      fail(name + " overlaps the " + g.lower.name + " wall");
    if (body.y >= upper.y_at(body.x) || upper.distance(c, 2 * body.radius) <= body.radius)
      fail(name + " overlaps the " + g.upper.name + " wall");
    for (std::size_t o = 0; o < b; ++o) {
      const CircleBody& other = g.bodies[o];
      if (std::hypot(body.x - other.x, body.y - other.y) <= body.radius + other.radius)
        fail(name + " overlaps body '" + other.name + "'");
    }
  }

  ParticleSet particles;
  particles.dx = dx;
  if (periodic) {
    particles.period_x = length;
    particles.x_origin = g.x_min;
  }
  const auto wrap = [&](double x) {
    return periodic ? x - length * std::floor((x - g.x_min) / length) : x;
  };

  const auto inside = [&](Point q) {
    const double x = wrap(q[0]);
    if (!periodic && (x <= g.x_min || x >= g.x_max)) return false;
    if (q[1] <= lower.y_at(x) || q[1] >= upper.y_at(x)) return false;
    for (const CircleBody& body : g.bodies)
      if (std::hypot(particles.separation_x(q[0], body.x), q[1] - body.y) <= body.radius) return false;
    return true;
  };
  // min(distance to the nearest wall, body or non-periodic end, cap).
  const auto clearance = [&](Point q, double cap) {
    double d = std::min(lower.distance(q, cap), upper.distance(q, cap));
    if (!periodic) d = std::min({d, std::abs(q[0] - g.x_min), std::abs(q[0] - g.x_max)});
    for (const CircleBody& body : g.bodies)
      d = std::min(d, std::hypot(particles.separation_x(q[0], body.x), q[1] - body.y) - body.radius);
    return d;
  };

  // --- Owners and boundary pieces.
  std::vector<Owner> owners;
  const auto add_owner = [&](const std::string& name, ParticleKind kind, double u, double v, double p,
                             const ChannelEnd* end, const CircleBody* body) {
    Owner o;
    o.group = particles.group_index(name);
    o.kind = kind;
    o.u = u;
    o.v = v;
    o.p = p;
    o.end = end;
    o.body = body;
    owners.push_back(o);
    return static_cast<int>(owners.size() - 1);
  };
  const int lower_owner = add_owner(g.lower.name, ParticleKind::boundary, g.lower.u, g.lower.v, 0, nullptr, nullptr);
  const int upper_owner = add_owner(g.upper.name, ParticleKind::boundary, g.upper.u, g.upper.v, 0, nullptr, nullptr);

  std::vector<std::vector<Piece>> loops;  // each closed: piece k's end is piece k+1's start
  int left_owner = -1, right_owner = -1;
  std::vector<Piece> lower_pieces = wall_pieces(g.lower, true, g, lower_owner);
  std::vector<Piece> upper_pieces = wall_pieces(g.upper, false, g, upper_owner);
  if (periodic) {
    loops.push_back(std::move(lower_pieces));
    loops.push_back(std::move(upper_pieces));
  } else {
    const auto end_owner = [&](const ChannelEnd& e) {
      switch (e.kind) {
        case EndKind::inlet: return add_owner(e.name, ParticleKind::inlet, 0, 0, 0, &e, nullptr);
        case EndKind::outlet: return add_owner(e.name, ParticleKind::outlet, 0, 0, e.pressure, &e, nullptr);
        default: return add_owner(e.name, ParticleKind::boundary, e.u, e.v, 0, &e, nullptr);
      }
    };
    left_owner = end_owner(g.left);
    right_owner = end_owner(g.right);
    // Counter-clockwise: lower left to right, right end up, upper right to left, left end down.
    std::vector<Piece> loop = std::move(lower_pieces);
    loop.push_back(segment_piece(lower.end(), upper.end(), {-1.0, 0.0}, dx, right_owner));
    for (auto it = upper_pieces.rbegin(); it != upper_pieces.rend(); ++it) {
      it->reverse();
      loop.push_back(std::move(*it));
    }
    loop.push_back(segment_piece(upper.start(), lower.start(), {1.0, 0.0}, dx, left_owner));
    loops.push_back(std::move(loop));
  }
  for (const CircleBody& body : g.bodies) {
    const int o = add_owner(body.name, ParticleKind::boundary, body.u, body.v, 0, nullptr, &body);
    loops.push_back({circle_piece(body, dx, o)});
  }

  // --- Boundary-type nodes and their dummy candidates.
  const int layers = g.dummy_layers;
  std::vector<Node> nodes;
  std::vector<Candidate> candidates;
  const double smooth_angle = pi / 6;  // normals closer than this: extrude along the mean normal
  // Extrusion of node `node` along its normal, layer spacing gap(depth); a body's
  // layers stop before reaching within 0.5 dx of its centre.
  const auto extrude = [&](int node, const auto& gap) {
    const Node& nd = nodes[static_cast<std::size_t>(node)];
    const CircleBody* body = owners[static_cast<std::size_t>(nd.owner)].body;
    for (int l = 1; l <= layers; ++l) {
      const double depth = l * dx;
      if (body != nullptr && body->radius - depth < 0.5 * dx) break;
      candidates.push_back({sub(nd.x, scale(depth, nd.n)), dx * gap(depth), node, l});
    }
  };
  for (const std::vector<Piece>& loop : loops) {
    const std::size_t m = loop.size();
    for (std::size_t i = 0; i < m; ++i) {
      const Piece& a = loop[(i + m - 1) % m];
      const Piece& b = loop[i];
      // The junction of a and b at b's start.
      {
        const Point na = a.nrm.back(), nb = b.nrm.front();
        const Point sum = add(na, nb);
        if (norm(sum) < 1e-6) fail("boundary pieces meet in a cusp at (" + num(b.pts[0][0]) + ", " + num(b.pts[0][1]) + ")");
        const Owner& oa = owners[static_cast<std::size_t>(a.owner)];
        int owner = b.owner;
        if (a.owner != b.owner) {
          const bool a_end = oa.end != nullptr;
          const int end = a_end ? a.owner : b.owner, wall = a_end ? b.owner : a.owner;
          const ChannelEnd* e = owners[static_cast<std::size_t>(end)].end;
          owner = e != nullptr && e->kind == EndKind::wall && g.ends_own_corners ? end : wall;
        }
        Node nd;
        nd.x = b.pts[0];
        nd.n = scale(1.0 / norm(sum), sum);
        nd.ds = 0.5 * (a.ds + b.ds);
        nd.owner = owner;
        nd.kind = ParticleKind::boundary;
        nd.u = owners[static_cast<std::size_t>(owner)].u;
        nd.v = owners[static_cast<std::size_t>(owner)].v;
        const bool wall_end = (oa.end != nullptr && oa.end->kind == EndKind::wall) ||
                              (owners[static_cast<std::size_t>(b.owner)].end != nullptr &&
                               owners[static_cast<std::size_t>(b.owner)].end->kind == EndKind::wall);
        if (g.mean_corner_velocity && a.owner != b.owner && wall_end) {
          nd.u = 0.5 * (oa.u + owners[static_cast<std::size_t>(b.owner)].u);
          nd.v = 0.5 * (oa.v + owners[static_cast<std::size_t>(b.owner)].v);
        }
        nodes.push_back(nd);
        const int id = static_cast<int>(nodes.size() - 1);
        const double angle = std::acos(std::clamp(dot(na, nb), -1.0, 1.0));
        if (angle < smooth_angle) {
          const std::size_t an = a.intervals();
          extrude(id, [&](double depth) { return 0.5 * (a.layer_gap(an, an - 1, depth) + b.layer_gap(0, 1, depth)); });
        } else {
          const Point tb = sub(b.pts[1], b.pts[0]);
          if (dot(na, tb) > 0) {
            // Fluid angle below 180 degrees: fill between the two extrusions.
            const double volume = dx * dx * std::abs(cross(na, nb));
            for (int p = 0; p <= layers; ++p)
              for (int q = 0; q <= layers; ++q) {
                if (p == 0 && q == 0) continue;
                candidates.push_back({sub(nd.x, add(scale(p * dx, na), scale(q * dx, nb))), volume, id, std::max(p, q)});
              }
          } else {
            // Above 180 degrees: the two extrusions overlap; each piece's end column.
            for (int l = 1; l <= layers; ++l) {
              candidates.push_back({sub(nd.x, scale(l * dx, na)), dx * dx, id, l});
              candidates.push_back({sub(nd.x, scale(l * dx, nb)), dx * dx, id, l});
            }
          }
        }
      }
      // The interior points of b.
      const Owner& o = owners[static_cast<std::size_t>(b.owner)];
      for (std::size_t k = 1; k < b.intervals(); ++k) {
        Node nd;
        nd.x = b.pts[k];
        nd.n = b.nrm[k];
        nd.ds = b.ds;
        nd.owner = b.owner;
        nd.kind = o.kind;
        if (o.kind == ParticleKind::inlet) {
          nd.u = o.end->inlet_u(nd.x[1]);
          nd.v = o.end->inlet_v ? o.end->inlet_v(nd.x[1]) : 0.0;
        } else if (o.kind == ParticleKind::outlet) {
          nd.p = o.p;
        } else {
          nd.u = o.u;
          nd.v = o.v;
        }
        nodes.push_back(nd);
        const int id = static_cast<int>(nodes.size() - 1);
        extrude(id, [&](double depth) { return 0.5 * (b.layer_gap(k, k - 1, depth) + b.layer_gap(k, k + 1, depth)); });
      }
    }
  }

  // --- Inlet flux. The inlet particles' flux, sum u_k ds, is the trapezoid
  // rule over the end closed by the wall corners, where u = 0. For a profile
  // that vanishes at the walls it is the profile's flux to O(dx^2); a profile
  // that does not (a uniform inlet) loses u ds / 2 at each corner, a
  // first-order deficit in the flow rate (2 % for the cylinder channel at
  // dx = 0.01, which took 2 % off its Cd). The "exact" rule scales the inlet's
  // u so that sum u_k ds is the integral of u(y) over the end (Simpson, 2000
  // intervals); a scale outside [0.5, 2] (a profile of both signs whose flux
  // the corners dominate) is left at 1.
  for (const auto& [end, owner, at] : {std::tuple{&g.left, left_owner, lower.start()}, std::tuple{&g.right, right_owner, lower.end()}}) {
    if (owner < 0 || end->kind != EndKind::inlet || end->inlet_flux != InletFlux::exact) continue;
    const double y_low = at[1], y_up = upper.y_at(at[0]);
    constexpr int intervals = 2000;
    const double step = (y_up - y_low) / intervals;
    double exact = end->inlet_u(y_low) + end->inlet_u(y_up);
    for (int k = 1; k < intervals; ++k) exact += (k % 2 == 1 ? 4.0 : 2.0) * end->inlet_u(y_low + k * step);
    exact *= step / 3;
    double nodal = 0;
    for (const Node& nd : nodes)
      if (nd.owner == owner && nd.kind == ParticleKind::inlet) nodal += nd.u * nd.ds;
    if (nodal == 0 || !(exact / nodal >= 0.5 && exact / nodal <= 2.0)) continue;
    for (Node& nd : nodes)
      if (nd.owner == owner && nd.kind == ParticleKind::inlet) nd.u *= exact / nodal;
  }

  // --- Fluid lattice.
  const double y0 = lower.start()[1];
  const long i_end = periodic ? columns - 1 : std::lround(std::ceil(length / dx));
  const long j_begin = static_cast<long>(std::floor((lower.min_y() - y0) / dx)) - 1;
  const long j_end = static_cast<long>(std::ceil((upper.max_y() - y0) / dx)) + 1;
  const double needed = g.wall_clearance * dx - tol;
  const double cap = std::max(2.0 * g.wall_clearance, 1.0) * dx;
  for (long j = j_begin; j <= j_end; ++j)
    for (long i = 0; i <= i_end; ++i) {
      const Point q{g.x_min + static_cast<double>(i) * dx, y0 + static_cast<double>(j) * dx};
      if (inside(q) && clearance(q, cap) >= needed) particles.add(q[0], q[1], dx * dx, ParticleKind::fluid);
    }
  const std::size_t fluid_count = particles.size();

  // --- Boundary-type particles.
  for (const Node& nd : nodes) {
    const auto a = static_cast<std::size_t>(particles.add(wrap(nd.x[0]), nd.x[1], nd.ds * dx, nd.kind));
    particles.prescribed_u[a] = nd.u;
    particles.prescribed_v[a] = nd.v;
    particles.prescribed_p[a] = nd.p;
    particles.normal_x[a] = nd.n[0];
    particles.normal_y[a] = nd.n[1];
    particles.ds[a] = nd.ds;
    particles.group[a] = owners[static_cast<std::size_t>(nd.owner)].group;
  }

  // --- Dummies, layer by layer (the shallower of two coincident dummies is kept).
  PointGrid grid(dx, period, g.x_min);  // the particles added so far
  for (std::size_t a = 0; a < particles.size(); ++a) grid.insert(a, particles.x[a], particles.y[a]);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& c1, const Candidate& c2) { return c1.layer < c2.layer; });
  for (const Candidate& c : candidates) {
    const Point q{wrap(c.x[0]), c.x[1]};
    const Node& nd = nodes[static_cast<std::size_t>(c.node)];
    if (inside(q) && clearance(q, dx) > 0.25 * dx) {
      const std::string& owner = particles.group_names[static_cast<std::size_t>(owners[static_cast<std::size_t>(nd.owner)].group)];
      fail("a dummy of the '" + owner + "' boundary at (" + num(q[0]) + ", " + num(q[1]) +
           ") falls inside the fluid (a body or wall too close to another, or a wall too curved for " +
           std::to_string(layers) + " dummy layers)");
    }
    // A body's own rings are not thinned: inside a circle they close in on
    // each other by design (spacing (r - depth)/r ds), and their volumes say so.
    const int group = particles.group[fluid_count + static_cast<std::size_t>(c.node)];
    const bool body = owners[static_cast<std::size_t>(nd.owner)].body != nullptr;
    const auto own_ring = [&](std::size_t a) {
      return body && particles.kind[a] == ParticleKind::dummy && particles.group[a] == group;
    };
    const double too_close = 0.5 * dx * (1 - 1e-9);
    if (grid.any_near(q[0], q[1], [&](std::size_t a) {
          return !own_ring(a) && std::hypot(particles.separation_x(q[0], particles.x[a]), q[1] - particles.y[a]) < too_close;
        }))
      continue;
    const auto d = static_cast<std::size_t>(particles.add(q[0], q[1], c.volume, ParticleKind::dummy));
    particles.link[d] = static_cast<int>(fluid_count) + c.node;
    particles.group[d] = particles.group[fluid_count + static_cast<std::size_t>(c.node)];
    grid.insert(d, q[0], q[1]);
  }
  return particles;
}

}  // namespace eisph
