#include "camera_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace snake_ddqn
{
namespace
{
constexpr double kInfinity = std::numeric_limits<double>::infinity();
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 sub(const Vec3& a, const Vec3& b) { return { a[0] - b[0], a[1] - b[1], a[2] - b[2] }; }

// Shading: ambient light plus one distant light (by default from above and to the side, so that a box's faces
// differ).
Vec3 lightDirection(const CameraAppearance& appearance)
{
  const Vec3 l = appearance.light_direction;
  const double n = std::sqrt(dot(l, l));
  return { l[0] / n, l[1] / n, l[2] / n };
}

/// The image's pixel rays: pixel (u, v) looks along forward + a[u] right + b[v] down, a unit step of depth
/// (the optical z) per unit of the ray's parameter t.
struct Rays
{
  Vec3 forward, right, down;
  std::vector<double> a, b;
  CameraIntrinsics k;
  int width, height;
};

/// The pixels a bounding sphere (centre, radius) can cover: [u0, u1] x [v0, v1]; empty (u0 > u1) when it lies
/// behind the camera or wholly beyond `far`.
struct PixelRect
{
  int u0, u1, v0, v1;
};

PixelRect coveredPixels(const Rays& rays, const Vec3& eye, const Vec3& centre, double radius, double far)
{
  const Vec3 c = sub(centre, eye);
  const double x = dot(c, rays.right), y = dot(c, rays.down), z = dot(c, rays.forward);
  const PixelRect none{ 1, 0, 1, 0 };
  if (z + radius <= 0.0 || z - radius > far)
    return none;
  PixelRect all{ 0, rays.width - 1, 0, rays.height - 1 };
  if (z - radius <= 1e-9)
    return all;
  // The sphere's points have x in [x - r, x + r] and z in [z - r, z + r], z > 0: bounds of x / z.
  auto lower = [&](double s) { return (s - radius) / (s - radius <= 0.0 ? z - radius : z + radius); };
  auto upper = [&](double s) { return (s + radius) / (s + radius >= 0.0 ? z - radius : z + radius); };
  const double u0 = std::floor(rays.k.fx * lower(x) + rays.k.cx), u1 = std::ceil(rays.k.fx * upper(x) + rays.k.cx);
  const double v0 = std::floor(rays.k.fy * lower(y) + rays.k.cy), v1 = std::ceil(rays.k.fy * upper(y) + rays.k.cy);
  if (u1 < 0.0 || v1 < 0.0 || u0 > rays.width - 1 || v0 > rays.height - 1)
    return none;
  all.u0 = std::max(0, static_cast<int>(u0));
  all.u1 = std::min(rays.width - 1, static_cast<int>(u1));
  all.v0 = std::max(0, static_cast<int>(v0));
  all.v1 = std::min(rays.height - 1, static_cast<int>(v1));
  return all;
}

/// The pixels the box centre + s0 e0 + s1 e1 + s2 e2 (s in [-1, 1]) can cover, its nearest depth in `nearest`:
/// the bounds of the projections of its corners in front of the camera and of the points where its edges cross
/// the plane a hair in front of the camera (the convex hull of those is the part of the box in front of it).
PixelRect coveredPixels(const Rays& rays, const Vec3& eye, const Vec3& centre, const std::array<Vec3, 3>& e,
                        double far, double& nearest)
{
  constexpr double kFront = 1e-9;  // [m]
  const PixelRect none{ 1, 0, 1, 0 };
  std::array<Vec3, 8> corners;  // camera coordinates: right, down, depth
  const Vec3 c = sub(centre, eye);
  for (int k = 0; k < 8; ++k)
  {
    Vec3 p = c;
    for (std::size_t a = 0; a < 3; ++a)
    {
      const double s = (k >> a) & 1 ? 1.0 : -1.0;
      for (std::size_t j = 0; j < 3; ++j)
        p[j] += s * e[a][j];
    }
    corners[static_cast<std::size_t>(k)] = Vec3{ dot(p, rays.right), dot(p, rays.down), dot(p, rays.forward) };
  }
  double x0 = kInfinity, x1 = -kInfinity, y0 = kInfinity, y1 = -kInfinity;
  nearest = kInfinity;
  auto add = [&](const Vec3& p) {
    x0 = std::min(x0, p[0] / p[2]);
    x1 = std::max(x1, p[0] / p[2]);
    y0 = std::min(y0, p[1] / p[2]);
    y1 = std::max(y1, p[1] / p[2]);
    nearest = std::min(nearest, p[2]);
  };
  for (const Vec3& p : corners)
    if (p[2] >= kFront)
      add(p);
  for (int k = 0; k < 8; ++k)
    for (int a = 0; a < 3; ++a)
    {
      const int m = k | (1 << a);
      if (m == k)
        continue;
      const Vec3& p = corners[static_cast<std::size_t>(k)];
      const Vec3& q = corners[static_cast<std::size_t>(m)];
      if ((p[2] < kFront) != (q[2] < kFront))
      {
        const double t = (kFront - p[2]) / (q[2] - p[2]);
        add(Vec3{ p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), kFront });
      }
    }
  if (!(nearest <= far))
    return none;
  const double u0 = std::floor(rays.k.fx * x0 + rays.k.cx), u1 = std::ceil(rays.k.fx * x1 + rays.k.cx);
  const double v0 = std::floor(rays.k.fy * y0 + rays.k.cy), v1 = std::ceil(rays.k.fy * y1 + rays.k.cy);
  if (u1 < 0.0 || v1 < 0.0 || u0 > rays.width - 1 || v0 > rays.height - 1)
    return none;
  return PixelRect{ static_cast<int>(std::max(0.0, u0)), static_cast<int>(std::min<double>(rays.width - 1, u1)),
                    static_cast<int>(std::max(0.0, v0)), static_cast<int>(std::min<double>(rays.height - 1, v1)) };
}

/// The nearest surface found so far per pixel.
struct HitBuffer
{
  std::vector<double> depth;  ///< [m], +infinity: none
  std::vector<std::uint16_t> label;
  std::vector<Colour> colour;  ///< shaded
  double ambient = 0.0, diffuse = 0.0;  ///< [1]

  void take(std::size_t i, double t, const Material& m, const Vec3& normal, const Vec3& light)
  {
    take(i, t, m.label, m.colour, normal, light);
  }
  void take(std::size_t i, double t, std::uint16_t material_label, const Colour& material_colour,
            const Vec3& normal, const Vec3& light)
  {
    const double shade = ambient + diffuse * std::max(0.0, dot(normal, light));
    depth[i] = t;
    label[i] = material_label;
    colour[i] = Colour{ material_colour.r * shade, material_colour.g * shade, material_colour.b * shade };
  }
};

/// A small integer hash of a ground square (x, y) to [0, 1): the same square gets the same shade on every CPU.
double squareHash(long long x, long long y)
{
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^
                    static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full;
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 32;
  return static_cast<double>(h >> 11) / 9007199254740992.0;  // 2^53
}

/// The ground's colour at the world point (x, y) [m].
Colour groundColour(const CameraAppearance& appearance, double x, double y)
{
  const Colour& a = appearance.ground;
  const Colour& b = appearance.ground_alternate;
  const long long ix = static_cast<long long>(std::floor(x / appearance.ground_tile));
  const long long iy = static_cast<long long>(std::floor(y / appearance.ground_tile));
  switch (appearance.ground_pattern)
  {
    case GroundPattern::PLAIN:
      return a;
    case GroundPattern::CHECKER:
      return ((ix + iy) % 2 == 0) ? a : b;
    case GroundPattern::STRIPES:
      return (ix % 2 == 0) ? a : b;
    case GroundPattern::MOTTLED:
    {
      const double w = squareHash(ix, iy);
      return Colour{ a.r + w * (b.r - a.r), a.g + w * (b.g - a.g), a.b + w * (b.b - a.b) };
    }
  }
  return a;
}

std::uint8_t toByte(double c)
{
  // Round half up: the same as std::lround for c in [0, 1], without a library call per channel.
  return static_cast<std::uint8_t>(255.0 * std::min(1.0, std::max(0.0, c)) + 0.5);
}

/// Calls hit(i, d) for every pixel i of `rect` with its ray direction d = forward + a right + b down
/// expressed in a shape's frame (fl, rl, dl: the three directions in it).
template <class Hit>
void eachPixel(const Rays& rays, const PixelRect& rect, const Vec3& fl, const Vec3& rl, const Vec3& dl, Hit hit)
{
  for (int v = rect.v0; v <= rect.v1; ++v)
  {
    const double b = rays.b[static_cast<std::size_t>(v)];
    const Vec3 row{ fl[0] + b * dl[0], fl[1] + b * dl[1], fl[2] + b * dl[2] };
    for (int u = rect.u0; u <= rect.u1; ++u)
    {
      const double a = rays.a[static_cast<std::size_t>(u)];
      const Vec3 d{ row[0] + a * rl[0], row[1] + a * rl[1], row[2] + a * rl[2] };
      hit(static_cast<std::size_t>(v) * static_cast<std::size_t>(rays.width) + static_cast<std::size_t>(u), d);
    }
  }
}

void renderGround(const Rays& rays, const Vec3& eye, const CameraAppearance& appearance, const Vec3& light,
                  HitBuffer& hits)
{
  if (!(eye[2] > 0.0))
    return;  // seen from above only
  const PixelRect all{ 0, rays.width - 1, 0, rays.height - 1 };
  const Vec3 up{ 0.0, 0.0, 1.0 };
  const bool plain = appearance.ground_pattern == GroundPattern::PLAIN;
  eachPixel(rays, all, rays.forward, rays.right, rays.down, [&](std::size_t i, const Vec3& d) {
    if (d[2] < 0.0)
    {
      const double t = -eye[2] / d[2];
      if (t < hits.depth[i])
        hits.take(i, t, kLabelGround,
                  plain ? appearance.ground : groundColour(appearance, eye[0] + t * d[0], eye[1] + t * d[1]), up,
                  light);
    }
  });
}

void renderBox(const Rays& rays, const Vec3& eye, const SceneBox& box, double far, const Vec3& light, HitBuffer& hits)
{
  const std::array<Vec3, 3>& r = box.rotation;
  std::array<Vec3, 3> e;
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t j = 0; j < 3; ++j)
      e[a][j] = r[a][j] * box.half_extents[a];
  double nearest = 0.0;
  const PixelRect rect = coveredPixels(rays, eye, box.centre, e, far, nearest);
  if (rect.u0 > rect.u1 || rect.v0 > rect.v1)
    return;
  auto local = [&](const Vec3& w) { return Vec3{ dot(r[0], w), dot(r[1], w), dot(r[2], w) }; };
  const Vec3 o = local(sub(eye, box.centre));
  const Vec3& h = box.half_extents;
  eachPixel(rays, rect, local(rays.forward), local(rays.right), local(rays.down), [&](std::size_t i, const Vec3& d) {
    if (hits.depth[i] < nearest)
      return;  // something nearer than all of the box
    double t_in = -kInfinity, t_out = kInfinity;
    int axis = -1;
    for (int k = 0; k < 3; ++k)
    {
      if (d[k] == 0.0)
      {
        if (std::abs(o[k]) > h[k])
          return;
        continue;
      }
      double t1 = (-h[k] - o[k]) / d[k], t2 = (h[k] - o[k]) / d[k];
      if (t1 > t2)
        std::swap(t1, t2);
      if (t1 > t_in)
      {
        t_in = t1;
        axis = k;
      }
      t_out = std::min(t_out, t2);
      if (t_in > t_out)
        return;
    }
    if (axis < 0 || !(t_in > 0.0) || !(t_in < hits.depth[i]))
      return;
    const double s = d[static_cast<std::size_t>(axis)] > 0.0 ? -1.0 : 1.0;
    const Vec3& n = r[static_cast<std::size_t>(axis)];
    hits.take(i, t_in, box.material, Vec3{ s * n[0], s * n[1], s * n[2] }, light);
  });
}

void renderCylinder(const Rays& rays, const Vec3& eye, const SceneCylinder& cyl, double far, const Vec3& light,
                    HitBuffer& hits)
{
  const std::array<Vec3, 3> e{ Vec3{ cyl.radius, 0.0, 0.0 }, Vec3{ 0.0, cyl.radius, 0.0 },
                               Vec3{ 0.0, 0.0, cyl.half_height } };
  double nearest = 0.0;
  const PixelRect rect = coveredPixels(rays, eye, cyl.centre, e, far, nearest);
  if (rect.u0 > rect.u1 || rect.v0 > rect.v1)
    return;
  const Vec3 o = sub(eye, cyl.centre);
  const double r2 = cyl.radius * cyl.radius, hh = cyl.half_height;
  const double c = o[0] * o[0] + o[1] * o[1] - r2;
  eachPixel(rays, rect, rays.forward, rays.right, rays.down, [&](std::size_t i, const Vec3& d) {
    if (hits.depth[i] < nearest)
      return;
    double t = kInfinity;
    Vec3 n{ 0.0, 0.0, 0.0 };
    const double a = d[0] * d[0] + d[1] * d[1];
    if (c > 0.0 && a > 0.0)
    {
      const double b = o[0] * d[0] + o[1] * d[1];
      const double disc = b * b - a * c;
      if (disc >= 0.0)
      {
        const double ts = (-b - std::sqrt(disc)) / a;
        if (ts > 0.0 && std::abs(o[2] + ts * d[2]) <= hh)
        {
          t = ts;
          n = Vec3{ (o[0] + ts * d[0]) / cyl.radius, (o[1] + ts * d[1]) / cyl.radius, 0.0 };
        }
      }
    }
    // The caps, when the camera is above the top or below the bottom.
    const double cap_z = o[2] > hh ? hh : (o[2] < -hh ? -hh : 0.0);
    if (cap_z != 0.0 && d[2] != 0.0)
    {
      const double tc = (cap_z - o[2]) / d[2];
      const double x = o[0] + tc * d[0], y = o[1] + tc * d[1];
      if (tc > 0.0 && tc < t && x * x + y * y <= r2)
      {
        t = tc;
        n = Vec3{ 0.0, 0.0, cap_z > 0.0 ? 1.0 : -1.0 };
      }
    }
    if (t < hits.depth[i])
      hits.take(i, t, cyl.material, n, light);
  });
}

void renderSphere(const Rays& rays, const Vec3& eye, const SceneSphere& sphere, double far, const Vec3& light,
                  HitBuffer& hits)
{
  const PixelRect rect = coveredPixels(rays, eye, sphere.centre, sphere.radius, far);
  if (rect.u0 > rect.u1 || rect.v0 > rect.v1)
    return;
  const Vec3 o = sub(eye, sphere.centre);
  const double c = dot(o, o) - sphere.radius * sphere.radius;
  if (!(c > 0.0))
    return;  // the camera inside
  eachPixel(rays, rect, rays.forward, rays.right, rays.down, [&](std::size_t i, const Vec3& d) {
    const double a = dot(d, d), b = dot(o, d);
    const double disc = b * b - a * c;
    if (disc < 0.0)
      return;
    const double t = (-b - std::sqrt(disc)) / a;
    if (t > 0.0 && t < hits.depth[i])
    {
      const double inv = 1.0 / sphere.radius;
      hits.take(i, t, sphere.material,
                Vec3{ (o[0] + t * d[0]) * inv, (o[1] + t * d[1]) * inv, (o[2] + t * d[2]) * inv }, light);
    }
  });
}
}  // namespace

void renderCameraScene(const CameraConfig& camera, const CameraPose& pose, const CameraScene& scene,
                       CameraFrame& frame, const CameraAppearance& appearance)
{
  appearance.validate();
  Rays rays;
  rays.k = cameraIntrinsics(camera);
  rays.width = camera.width;
  rays.height = camera.height;
  rays.forward = pose.forward;
  rays.right = Vec3{ -pose.left[0], -pose.left[1], -pose.left[2] };
  rays.down = Vec3{ -pose.up[0], -pose.up[1], -pose.up[2] };
  rays.a.resize(static_cast<std::size_t>(camera.width));
  rays.b.resize(static_cast<std::size_t>(camera.height));
  for (int u = 0; u < camera.width; ++u)
    rays.a[static_cast<std::size_t>(u)] = (u - rays.k.cx) / rays.k.fx;
  for (int v = 0; v < camera.height; ++v)
    rays.b[static_cast<std::size_t>(v)] = (v - rays.k.cy) / rays.k.fy;

  const std::size_t n = static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  HitBuffer hits;
  hits.depth.assign(n, kInfinity);
  hits.label.assign(n, kLabelNone);
  hits.colour.assign(n, appearance.sky);
  hits.ambient = appearance.ambient;
  hits.diffuse = appearance.diffuse;
  const Vec3 light = lightDirection(appearance);
  const Vec3& eye = pose.position;
  renderGround(rays, eye, appearance, light, hits);
  for (const SceneBox& box : scene.boxes)
    renderBox(rays, eye, box, camera.far, light, hits);
  for (const SceneCylinder& cylinder : scene.cylinders)
    renderCylinder(rays, eye, cylinder, camera.far, light, hits);
  for (const SceneSphere& sphere : scene.spheres)
    renderSphere(rays, eye, sphere, camera.far, light, hits);

  frame.width = camera.width;
  frame.height = camera.height;
  frame.rgb.resize(3 * n);
  frame.depth.resize(n);
  frame.labels.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double t = hits.depth[i];
    Colour c = hits.colour[i];
    std::uint16_t label = hits.label[i];
    float depth = static_cast<float>(t);
    if (t > camera.far)
    {
      c = appearance.sky;
      label = kLabelNone;
      depth = std::numeric_limits<float>::infinity();
    }
    else if (t < camera.near)
    {
      depth = -std::numeric_limits<float>::infinity();
    }
    frame.rgb[3 * i] = toByte(c.r);
    frame.rgb[3 * i + 1] = toByte(c.g);
    frame.rgb[3 * i + 2] = toByte(c.b);
    frame.depth[i] = depth;
    frame.labels[i] = label;
  }
}

}  // namespace snake_ddqn
