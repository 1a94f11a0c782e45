// SPDX-License-Identifier: BSD-3-Clause
#include "Common/TetQuality.h"

#include "Common/Geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crystalmesh
{
TetQuality ComputeTetQuality(
  const double p0[3], const double p1[3], const double p2[3], const double p3[3])
{
  TetQuality q;
  const double* p[4] = { p0, p1, p2, p3 };
  double longest = 0.0;
  for (const auto& e : TetEdges)
  {
    longest = std::max(longest, std::sqrt(Distance2(p[e[0]], p[e[1]])));
  }
  double a[3], b[3], c[3], n[3];
  Sub(p1, p0, a);
  Sub(p2, p0, b);
  Sub(p3, p0, c);
  Cross(a, b, n);
  const double vol6 = Dot(n, c);
  q.Volume = vol6 / 6.0;

  // Outward normals of the four faces (length = twice the face area).
  double normals[4][3];
  double minAltitude = std::numeric_limits<double>::infinity();
  for (int f = 0; f < 4; ++f)
  {
    const double* u = p[TetFaces[f][0]];
    double e1[3], e2[3], toOpposite[3];
    Sub(p[TetFaces[f][1]], u, e1);
    Sub(p[TetFaces[f][2]], u, e2);
    Sub(p[f], u, toOpposite);
    Cross(e1, e2, normals[f]);
    if (Dot(normals[f], toOpposite) > 0)
    {
      for (double& x : normals[f])
      {
        x = -x;
      }
    }
    const double area2 = Norm(normals[f]);
    minAltitude = area2 > 0 ? std::min(minAltitude, std::abs(vol6) / area2) : 0;
  }
  q.AspectRatio =
    minAltitude > 0 ? longest / minAltitude : std::numeric_limits<double>::infinity();

  if (vol6 == 0.0)
  {
    q.MinDihedral = 0.0;
    q.MaxDihedral = 180.0;
    return q;
  }
  // The dihedral angle at edge e is between the faces opposite its other two corners.
  q.MinDihedral = 180.0;
  q.MaxDihedral = 0.0;
  for (int e = 0; e < 6; ++e)
  {
    const double* nk = normals[TetEdges[OppositeEdge[e]][0]];
    const double* nl = normals[TetEdges[OppositeEdge[e]][1]];
    const double denom = Norm(nk) * Norm(nl);
    const double cosAngle = denom > 0 ? -Dot(nk, nl) / denom : 1.0;
    const double angle = Degrees(std::acos(std::clamp(cosAngle, -1.0, 1.0)));
    q.MinDihedral = std::min(q.MinDihedral, angle);
    q.MaxDihedral = std::max(q.MaxDihedral, angle);
  }
  return q;
}
}
