// SPDX-License-Identifier: BSD-3-Clause
// Private to CrystalMesh::IO: what vtkTetMeshWriter hands its format
// subclasses (the checked mesh and its boundary), and a buffered text file
// that writes numbers exactly and reports write errors.
#ifndef vtkCrystalMeshWriterSupport_h
#define vtkCrystalMeshWriterSupport_h

#include "Common/MeshFaces.h"
#include "vtkType.h"

#include <array>
#include <cstdio>
#include <string>
#include <vector>

/** A tet mesh as the writers see it: checked, with its boundary. */
struct vtkTetMeshWriterMesh
{
  std::vector<crystalmesh::Point> Points;
  std::vector<crystalmesh::Tet> Tets;
  /** Sorted by tet, wound outward (see crystalmesh::FindBoundaryFaces). */
  std::vector<crystalmesh::BoundaryFace> Boundary;
  /** 1 for the corners of boundary faces. */
  std::vector<char> OnBoundary;
  vtkIdType NumberOfBoundaryNodes = 0;
};

namespace crystalmesh
{
/**
 * A text file written through a buffer. Doubles are written in their
 * shortest form that reads back to the same double, so a file holds exactly
 * the mesh's coordinates. Every call after a failure does nothing; Close()
 * says whether everything reached the disk.
 */
class TextFile
{
public:
  TextFile() = default;
  ~TextFile();
  TextFile(const TextFile&) = delete;
  TextFile& operator=(const TextFile&) = delete;

  /** Open for writing; false with a message naming the path and the reason. */
  bool Open(const std::string& path, std::string& error);
  TextFile& operator<<(const char* text);
  TextFile& operator<<(const std::string& text);
  TextFile& operator<<(char c);
  TextFile& operator<<(int v) { return this->Integer(v); }
  TextFile& operator<<(long v) { return this->Integer(v); }
  TextFile& operator<<(long long v) { return this->Integer(v); }
  TextFile& operator<<(unsigned long v) { return this->Integer(static_cast<long long>(v)); }
  TextFile& operator<<(double v);
  /** Flush and close; false with a message when anything failed to write. */
  bool Close(std::string& error);

private:
  TextFile& Integer(long long v);
  void Flush();
  std::FILE* File = nullptr;
  std::string Path;
  std::string Buffer;
  int Errno = 0;
};
}

#endif
