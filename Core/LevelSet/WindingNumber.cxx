// SPDX-License-Identifier: BSD-3-Clause
#include "LevelSet/WindingNumber.h"

#include <algorithm>
#include <cmath>

namespace crystalmesh
{
namespace
{
constexpr uint32_t LeafSize = 8;
constexpr double FourPi = 4.0 * 3.14159265358979323846;

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Half the cross product of a triangle's edges (corners x[0..8]): its area
// times its unit normal, the normal's direction its corner order.
void AreaVector(const double* x, double n[3])
{
  const double e1[3] = { x[3] - x[0], x[4] - x[1], x[5] - x[2] };
  const double e2[3] = { x[6] - x[0], x[7] - x[1], x[8] - x[2] };
  n[0] = 0.5 * (e1[1] * e2[2] - e1[2] * e2[1]);
  n[1] = 0.5 * (e1[2] * e2[0] - e1[0] * e2[2]);
  n[2] = 0.5 * (e1[0] * e2[1] - e1[1] * e2[0]);
}
}

//------------------------------------------------------------------------------
double WindingNumber::SolidAngle(
  const double a[3], const double b[3], const double c[3], const double p[3])
{
  const double u[3] = { a[0] - p[0], a[1] - p[1], a[2] - p[2] };
  const double v[3] = { b[0] - p[0], b[1] - p[1], b[2] - p[2] };
  const double w[3] = { c[0] - p[0], c[1] - p[1], c[2] - p[2] };
  const double lu = std::sqrt(Dot(u, u)), lv = std::sqrt(Dot(v, v)), lw = std::sqrt(Dot(w, w));
  const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
    u[2] * (v[0] * w[1] - v[1] * w[0]);
  const double den = lu * lv * lw + Dot(u, v) * lw + Dot(u, w) * lv + Dot(v, w) * lu;
  return 2.0 * std::atan2(det, den);
}

//------------------------------------------------------------------------------
WindingNumber::WindingNumber(const std::vector<std::array<float, 3>>& points,
  const std::vector<std::array<uint32_t, 3>>& triangles, double accuracy)
  : Accuracy(accuracy)
{
  this->Triangles.reserve(triangles.size());
  for (const auto& t : triangles)
  {
    std::array<double, 9> corners;
    for (int k = 0; k < 3; ++k)
    {
      for (int a = 0; a < 3; ++a)
      {
        corners[3 * k + a] = points[t[k]][a];
      }
    }
    this->Triangles.push_back(corners);
  }
  if (!this->Triangles.empty())
  {
    this->Nodes.reserve(2 * this->Triangles.size() / LeafSize + 2);
    this->Build(0, static_cast<uint32_t>(this->Triangles.size()));
  }
}

//------------------------------------------------------------------------------
// Split at the median centroid along the longest side of the centroids' box;
// each node keeps its dipole: area-weighted centre, summed area vector and
// the radius of a ball about the centre that holds every corner.
int32_t WindingNumber::Build(uint32_t first, uint32_t count)
{
  const int32_t index = static_cast<int32_t>(this->Nodes.size());
  this->Nodes.emplace_back();
  auto begin = this->Triangles.begin() + first, end = begin + count;
  double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  double centre[3] = { 0, 0, 0 }, vector[3] = { 0, 0, 0 }, mean[3] = { 0, 0, 0 }, area = 0;
  for (auto t = begin; t != end; ++t)
  {
    const double* x = t->data();
    double n[3];
    AreaVector(x, n);
    const double a = std::sqrt(Dot(n, n));
    for (int k = 0; k < 3; ++k)
    {
      const double c = (x[k] + x[3 + k] + x[6 + k]) / 3.0;
      lo[k] = std::min(lo[k], c);
      hi[k] = std::max(hi[k], c);
      centre[k] += a * c;
      mean[k] += c;
      vector[k] += n[k];
    }
    area += a;
  }
  for (int k = 0; k < 3; ++k)
  {
    centre[k] = area > 0 ? centre[k] / area : mean[k] / count;
  }
  double radius = 0, moment[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 }, spread[27];
  std::fill(spread, spread + 27, 0.0);
  for (auto t = begin; t != end; ++t)
  {
    const double* x = t->data();
    double n[3];
    AreaVector(x, n);
    // About c: g the centroid, u the corners; the triangle's exact moments
    // are int (x - c) = A g and int (x - c)(x - c)^T = A (sum u u^T + 9 g g^T) / 12.
    double g[3], u[3][3];
    for (int j = 0; j < 3; ++j)
    {
      g[j] = (x[j] + x[3 + j] + x[6 + j]) / 3.0 - centre[j];
      for (int v = 0; v < 3; ++v)
      {
        u[v][j] = x[3 * v + j] - centre[j];
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        moment[3 * i + j] += n[i] * g[j];
        for (int k = 0; k < 3; ++k)
        {
          const double second = (u[0][j] * u[0][k] + u[1][j] * u[1][k] + u[2][j] * u[2][k] + 9 * g[j] * g[k]) / 12.0;
          spread[9 * i + 3 * j + k] += n[i] * second;
        }
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      const double* x = t->data() + 3 * k;
      const double d[3] = { x[0] - centre[0], x[1] - centre[1], x[2] - centre[2] };
      radius = std::max(radius, std::sqrt(Dot(d, d)));
    }
  }
  Node& node = this->Nodes[index];
  std::copy(centre, centre + 3, node.Centre);
  std::copy(vector, vector + 3, node.AreaVector);
  std::copy(moment, moment + 9, node.Moment);
  std::copy(spread, spread + 27, node.Spread);
  node.Radius = radius;
  node.First = first;
  node.Count = count;
  if (count > LeafSize)
  {
    int axis = 0;
    for (int k = 1; k < 3; ++k)
    {
      axis = hi[k] - lo[k] > hi[axis] - lo[axis] ? k : axis;
    }
    const uint32_t half = count / 2;
    auto key = [axis](const std::array<double, 9>& t) { return t[axis] + t[3 + axis] + t[6 + axis]; };
    std::nth_element(begin, begin + half, end,
      [&](const std::array<double, 9>& a, const std::array<double, 9>& b) { return key(a) < key(b); });
    const int32_t left = this->Build(first, half);
    const int32_t right = this->Build(first + half, count - half);
    this->Nodes[index].Left = left;
    this->Nodes[index].Right = right;
  }
  return index;
}

//------------------------------------------------------------------------------
double WindingNumber::Leaf(const Node& node, const double p[3]) const
{
  double sum = 0;
  for (uint32_t t = node.First; t < node.First + node.Count; ++t)
  {
    const double* x = this->Triangles[t].data();
    sum += SolidAngle(x, x + 3, x + 6, p);
  }
  return sum;
}

//------------------------------------------------------------------------------
double WindingNumber::Evaluate(const double p[3], double accuracy) const
{
  if (this->Nodes.empty())
  {
    return 0;
  }
  double sum = 0;
  int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    const double d[3] = { node.Centre[0] - p[0], node.Centre[1] - p[1], node.Centre[2] - p[2] };
    const double distance2 = Dot(d, d);
    const double far = accuracy * node.Radius;
    if (distance2 > far * far)
    {
      // (x - p) / |x - p|^3 about x = c: its value, and its Jacobian
      // (I - 3 r r^T / |r|^2) / |r|^3 against the moment.
      // and its Hessian, (15 r_i r_j r_k / |r|^2 - 3 (d_ij r_k + d_ik r_j + d_jk r_i)) / |r|^5,
      // against the spread (symmetric in j, k), halved.
      const double inv3 = 1.0 / (distance2 * std::sqrt(distance2));
      double first = 0, cubic = 0, traces = 0, diagonal = 0;
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          first += ((i == j ? 1.0 : 0.0) - 3.0 * d[i] * d[j] / distance2) * node.Moment[3 * i + j];
          const double* row = node.Spread + 9 * i + 3 * j;
          cubic += d[i] * d[j] * (row[0] * d[0] + row[1] * d[1] + row[2] * d[2]);
          diagonal += node.Spread[9 * i + 3 * i + j] * d[j]; // S_iij r_j
        }
        traces += d[i] * (node.Spread[9 * i] + node.Spread[9 * i + 4] + node.Spread[9 * i + 8]);
      }
      const double second = 0.5 * (15.0 * cubic / distance2 - 3.0 * (2.0 * diagonal + traces)) / distance2;
      sum += (Dot(d, node.AreaVector) + first + second) * inv3;
    }
    else if (node.Left < 0)
    {
      sum += this->Leaf(node, p);
    }
    else
    {
      stack[top++] = node.Left;
      stack[top++] = node.Right;
    }
  }
  return sum / FourPi;
}

//------------------------------------------------------------------------------
double WindingNumber::Exact(const double p[3]) const
{
  double sum = 0;
  for (const auto& t : this->Triangles)
  {
    sum += SolidAngle(t.data(), t.data() + 3, t.data() + 6, p);
  }
  return sum / FourPi;
}
}
