// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOFFSurfaceReader.h"

#include "vtkCellArray.h"
#include "vtkCrystalMeshDataSupport.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkOFFSurfaceReader);

vtkOFFSurfaceReader::vtkOFFSurfaceReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkOFFSurfaceReader::~vtkOFFSurfaceReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkOFFSurfaceReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!this->FileName)
  {
    vtkErrorMacro("no FileName set");
    return 0;
  }
  std::ifstream in(this->FileName);
  if (!in)
  {
    vtkErrorMacro("cannot open '" << this->FileName << "'");
    return 0;
  }
  // Tokens with comments removed.
  std::vector<std::string> lines;
  std::string line;
  std::stringstream tokens;
  while (std::getline(in, line))
  {
    const auto hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    tokens << line << '\n';
  }
  std::string header;
  tokens >> header;
  long long nv = 0, nf = 0, ne = 0;
  if (header.size() >= 3 && header.compare(header.size() - 3, 3, "OFF") == 0)
  {
    tokens >> nv >> nf >> ne;
  }
  else
  {
    nv = std::stoll(header);
    tokens >> nf >> ne;
  }
  if (!tokens || nv <= 0 || nf <= 0)
  {
    vtkErrorMacro("'" << this->FileName << "' is not an OFF file with vertices and faces");
    return 0;
  }
  auto points = crystalmesh::NewPoints(nv);
  for (long long v = 0; v < nv; ++v)
  {
    double x[3];
    tokens >> x[0] >> x[1] >> x[2];
    points->SetPoint(v, x);
  }
  vtkNew<vtkCellArray> polys;
  std::getline(tokens, line); // rest of the last vertex line
  for (long long f = 0; f < nf && std::getline(tokens, line);)
  {
    std::istringstream face(line);
    long long k;
    if (!(face >> k))
    {
      continue; // blank line
    }
    std::vector<vtkIdType> ids(k);
    for (auto& id : ids)
    {
      face >> id;
      if (!face || id < 0 || id >= nv)
      {
        vtkErrorMacro("face " << f << " of '" << this->FileName << "' has a bad vertex index");
        return 0;
      }
    }
    polys->InsertNextCell(k, ids.data());
    ++f;
  }
  if (!tokens && polys->GetNumberOfCells() < nf)
  {
    vtkErrorMacro("'" << this->FileName << "' ends after " << polys->GetNumberOfCells() << " of "
                      << nf << " faces");
    return 0;
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  return 1;
}

//------------------------------------------------------------------------------
void vtkOFFSurfaceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
