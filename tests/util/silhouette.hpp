#pragma once
// How far a mesh's silhouette is from the exact iso-surface's, in pixels of a view: what
// a person sees of the faceting (paper-white facets and dark outline slivers along the
// outline when it is large). Written for the tests, independently of src/mesh.
//
// Scan lines (every `stride`-th pixel row and column of a width x height view through
// `cam`): along each, the mesh's outline crossings are found from its coverage at pixel
// centres (ray casts), then both outlines are located to 1/100 px by bisection: the mesh's
// by ray casts, the exact one by the field's peak along the ray (sampled every
// `step` world units through the field's bounds, refined by golden section) against
// the iso-value. The difference along the scan line is turned into a distance across
// the outline with the outline's direction from the field gradient at the grazing point;
// crossings where the outline runs within 60 degrees of the scan line are left to the
// other direction's scan. Where the exact outline is not within kMaxPx of a mesh crossing
// (a part the mesh lost or invented) the sample counts as kMaxPx.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "implicit/field.hpp"
#include "implicit/scalis_kernel.hpp"
#include "mesh/ray_cast.hpp"
#include "mesh/tri_mesh.hpp"
#include "model/camera.hpp"

namespace bs::test {

struct SilhouetteDeviation {
  double max_px = 0.0;
  double mean_px = 0.0;
  std::size_t samples = 0;
};

class SilhouetteProbe {
public:
  static constexpr double kMaxPx = 6.0;  // deviations beyond are counted as this

  SilhouetteProbe(const Field& field, const TriMesh& mesh, const Camera& cam, glm::ivec2 size, double step)
      : m_field(field), m_mesh(mesh), m_caster(mesh), m_cam(cam), m_size(size), m_step(step) {
    m_cam.aspect = float(size.x) / float(size.y);
  }

  SilhouetteDeviation measure(int stride) const {
    std::vector<double> d;
    for (int y = stride / 2; y < m_size.y; y += stride) scan(true, y, d);
    for (int x = stride / 2; x < m_size.x; x += stride) scan(false, x, d);
    SilhouetteDeviation out;
    out.samples = d.size();
    for (double v : d) {
      out.max_px = std::max(out.max_px, v);
      out.mean_px += v;
    }
    if (!d.empty()) out.mean_px /= double(d.size());
    return out;
  }

private:
  Ray ray(double u, double v) const {
    return m_cam.ray_through(glm::vec2(float(u / m_size.x), float(v / m_size.y)));
  }
  bool mesh_covers(double u, double v) const { return m_caster.cast(ray(u, v)).has_value(); }

  // The field's largest value along the ray, and where.
  double peak(const Ray& r, glm::dvec3* at = nullptr) const {
    const AABB b = m_field.bounds();
    double t0 = 0.0, t1 = 1e30;
    for (int a = 0; a < 3; ++a) {
      const double o = r.origin[a], dir = r.direction[a];
      if (std::abs(dir) < 1e-12) {
        if (o < b.min[a] || o > b.max[a]) return 0.0;
        continue;
      }
      double ta = (b.min[a] - o) / dir, tb = (b.max[a] - o) / dir;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (!(t1 > t0)) return 0.0;
    const glm::dvec3 o(r.origin), dir(r.direction);
    const auto f = [&](double t) { return m_field.value_d(o + t * dir); };
    double best_t = t0, best = f(t0);
    for (double t = t0 + m_step; t <= t1; t += m_step) {
      const double v = f(t);
      if (v > best) best = v, best_t = t;
    }
    double lo = std::max(t0, best_t - m_step), hi = std::min(t1, best_t + m_step);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = hi - g * (hi - lo), c = lo + g * (hi - lo), fa = f(a), fc = f(c);
    for (int i = 0; i < 40; ++i) {
      if (fa > fc) {
        hi = c, c = a, fc = fa, a = hi - g * (hi - lo), fa = f(a);
      } else {
        lo = a, a = c, fa = fc, c = lo + g * (hi - lo), fc = f(c);
      }
    }
    const double t = 0.5 * (lo + hi), v = f(t);
    if (at) *at = o + (v >= best ? t : best_t) * dir;
    return std::max(v, best);
  }
  bool field_covers(double u, double v) const { return peak(ray(u, v)) > scalis::kIso; }

  // |cos| of the angle between the scan direction and a surface normal's image.
  double scan_cosine(bool row, const glm::dvec3& n) const {
    const glm::dvec2 img(glm::dot(n, glm::dvec3(m_cam.right())), -glm::dot(n, glm::dvec3(m_cam.up())));
    const double len = glm::length(img);
    return len > 0.0 ? std::abs(row ? img.x : img.y) / len : 0.0;
  }

  template <class Covers>
  static double bisect(double a, double b, bool ca, Covers&& covers) {
    for (int i = 0; i < 14; ++i) {
      const double m = 0.5 * (a + b);
      (covers(m) == ca ? a : b) = m;
    }
    return 0.5 * (a + b);
  }

  void scan(bool row, int line, std::vector<double>& out) const {
    const double c = line + 0.5;
    const int n = row ? m_size.x : m_size.y;
    const auto at = [&](double s) { return row ? glm::dvec2(s, c) : glm::dvec2(c, s); };
    const auto mesh = [&](double s) { const auto p = at(s); return mesh_covers(p.x, p.y); };
    const auto field = [&](double s) { const auto p = at(s); return field_covers(p.x, p.y); };
    bool prev = mesh(0.5);
    for (int i = 1; i < n; ++i) {
      const bool cur = mesh(i + 0.5);
      if (cur == prev) continue;
      const double sm = bisect(i - 0.5, i + 0.5, prev, mesh);
      prev = cur;
      // The outline's direction from the mesh's normal just inside it (a grazing ray: the
      // normal is nearly perpendicular to it and projects onto the outline's normal).
      const auto in = at(cur ? sm + 0.05 : sm - 0.05);
      const auto hit = m_caster.cast(ray(in.x, in.y));
      if (!hit || !(scan_cosine(row, glm::dvec3(hit->normal)) >= 0.5)) continue;
      // The exact outline: a change of the field's coverage within kMaxPx of the mesh's.
      double lo = sm - 1.0, hi = sm + 1.0;
      bool flo = field(lo), fhi = field(hi);
      while (flo == fhi && hi - sm < kMaxPx) {
        lo -= 1.0, hi += 1.0;
        flo = field(lo), fhi = field(hi);
      }
      if (flo == fhi) {
        out.push_back(kMaxPx);
        continue;
      }
      const double sf = bisect(lo, hi, flo, field);
      // The exact outline's direction, from the field gradient at the grazing point.
      glm::dvec3 p;
      const auto q = at(sf);
      peak(ray(q.x, q.y), &p);
      const double cos_scan = scan_cosine(row, glm::dvec3(m_field.gradient(glm::vec3(p))));
      if (!(cos_scan >= 0.5)) continue;
      out.push_back(std::abs(sm - sf) * cos_scan);
    }
  }

  const Field& m_field;
  const TriMesh& m_mesh;
  MeshRayCaster m_caster;
  Camera m_cam;
  glm::ivec2 m_size;
  double m_step;
};

}  // namespace bs::test
