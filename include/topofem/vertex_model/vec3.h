#pragma once
// A plain 3-vector for the inner loops of the vertex model (forces, polarity,
// integrators). The tissue's connectivity and stored data live in a CGAL
// Surface_mesh (tissue.h); the hot loops work on flat arrays of Vec3.

#include <cmath>

namespace topofem::vertex_model
{
  struct Vec3
  {
    double x = 0, y = 0, z = 0;

    Vec3 &
    operator+=(const Vec3 &b)
    {
      x += b.x;
      y += b.y;
      z += b.z;
      return *this;
    }
    Vec3 &
    operator-=(const Vec3 &b)
    {
      x -= b.x;
      y -= b.y;
      z -= b.z;
      return *this;
    }
    Vec3 &
    operator*=(const double s)
    {
      x *= s;
      y *= s;
      z *= s;
      return *this;
    }
  };

  inline Vec3
  operator+(Vec3 a, const Vec3 &b)
  {
    return a += b;
  }
  inline Vec3
  operator-(Vec3 a, const Vec3 &b)
  {
    return a -= b;
  }
  inline Vec3
  operator-(const Vec3 &a)
  {
    return {-a.x, -a.y, -a.z};
  }
  inline Vec3
  operator*(const double s, Vec3 a)
  {
    return a *= s;
  }
  inline Vec3
  operator*(Vec3 a, const double s)
  {
    return a *= s;
  }
  inline double
  dot(const Vec3 &a, const Vec3 &b)
  {
    return a.x * b.x + a.y * b.y + a.z * b.z;
  }
  inline Vec3
  cross(const Vec3 &a, const Vec3 &b)
  {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  inline double
  norm(const Vec3 &a)
  {
    return std::sqrt(dot(a, a));
  }
  // a / |a|, or the zero vector for a = 0.
  inline Vec3
  normalized(const Vec3 &a)
  {
    const double n = norm(a);
    return n > 0 ? (1.0 / n) * a : Vec3{};
  }
  // The part of a perpendicular to the unit vector n.
  inline Vec3
  tangential(const Vec3 &a, const Vec3 &n)
  {
    return a - dot(a, n) * n;
  }

  // Solves the symmetric 3x3 system M w = b (M given by its rows); returns 0
  // if M is singular to round-off.
  Vec3
  solve_3x3(const double M[3][3], const Vec3 &b);
} // namespace topofem::vertex_model
