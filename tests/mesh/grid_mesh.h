#pragma once
// A regular n×m grid of unit squares split into triangles: a disc with known counts.
#include "recto/mesh/triangle_mesh.h"

namespace recto::mesh::test {

inline TriangleMesh gridMesh(int n, int m, double spacing = 1.0) {
  TriangleMesh mesh;
  mesh.V.resize((n + 1) * (m + 1), 3);
  for (int j = 0; j <= m; ++j) {
    for (int i = 0; i <= n; ++i) mesh.V.row(j * (n + 1) + i) << i * spacing, j * spacing, 0.0;
  }
  mesh.F.resize(2 * n * m, 3);
  int f = 0;
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      mesh.F.row(f++) << a, b, d;
      mesh.F.row(f++) << a, d, c;
    }
  }
  return mesh;
}

}  // namespace recto::mesh::test
