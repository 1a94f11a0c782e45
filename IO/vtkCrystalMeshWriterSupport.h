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
#include <utility>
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

  // Several materials (the input's integer cell array Material): empty for one.
  /** Each tet's material label. */
  std::vector<int> Materials;
  /** The labels, ascending. */
  std::vector<int> Labels;
  /** Faces between two materials, as faces of the tet of the lower label, wound out of it. */
  std::vector<crystalmesh::BoundaryFace> Interfaces;
  /** The label across each of Interfaces (the higher). */
  std::vector<int> Across;
  /** The pairs of labels (lower, higher) that share faces, ascending: an interface's rank. */
  std::vector<std::pair<int, int>> Pairs;

  bool HasMaterials() const { return !this->Materials.empty(); }
  /** The rank in Pairs of interface face f. */
  int PairOf(std::size_t f) const;
  /** The rank in Labels of a label. */
  int RankOf(int label) const;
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
