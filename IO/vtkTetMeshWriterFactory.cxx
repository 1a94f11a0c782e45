// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTetMeshWriterFactory.h"

#include "vtkAbaqusMeshWriter.h"
#include "vtkGmshMeshWriter.h"
#include "vtkMeditMeshWriter.h"
#include "vtkTetGenMeshWriter.h"

#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLUnstructuredGridWriter.h"
#include "vtkXMLWriter.h"

#include <algorithm>
#include <cctype>
#include <string>

vtkStandardNewMacro(vtkTetMeshWriterFactory);

namespace
{
// The formats, by extension.
struct Format
{
  const char* Extension;
  vtkAlgorithm* (*Make)();
};

template <typename Writer>
vtkAlgorithm* Make()
{
  return Writer::New();
}

vtkAlgorithm* MakeVTU()
{
  vtkXMLUnstructuredGridWriter* writer = vtkXMLUnstructuredGridWriter::New();
  vtkTetMeshWriterFactory::SetXMLOptions(writer);
  return writer;
}

const Format Formats[] = { { "vtu", &MakeVTU }, { "msh", &Make<vtkGmshMeshWriter> },
  { "mesh", &Make<vtkMeditMeshWriter> }, { "node", &Make<vtkTetGenMeshWriter> },
  { "inp", &Make<vtkAbaqusMeshWriter> } };

const Format* Find(const char* fileName)
{
  std::string f = fileName ? fileName : "";
  std::transform(f.begin(), f.end(), f.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const Format& format : Formats)
  {
    const std::string tail = std::string(".") + format.Extension;
    if (f.size() > tail.size() && f.compare(f.size() - tail.size(), tail.size(), tail) == 0)
    {
      return &format;
    }
  }
  return nullptr;
}
}

//------------------------------------------------------------------------------
void vtkTetMeshWriterFactory::SetXMLOptions(vtkXMLWriter* writer)
{
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1);
}

//------------------------------------------------------------------------------
vtkAlgorithm* vtkTetMeshWriterFactory::NewWriter(const char* fileName)
{
  const Format* format = Find(fileName);
  if (!format)
  {
    return nullptr;
  }
  vtkAlgorithm* writer = format->Make();
  if (auto xml = vtkXMLUnstructuredGridWriter::SafeDownCast(writer))
  {
    xml->SetFileName(fileName);
  }
  else
  {
    vtkTetMeshWriter::SafeDownCast(writer)->SetFileName(fileName);
  }
  return writer;
}

//------------------------------------------------------------------------------
// meshio (and other readers of .vtu outside VTK) know only numeric arrays, and
// stop at a String one ("Illegal data type 'String'"). In the file each text
// record is therefore bytes: a UInt8 array of the same name, holding its
// values' UTF-8, each ended by a NUL. Python: bytes(a).decode().split("\0")[:-1].
namespace
{
vtkSmartPointer<vtkFieldData> TextAsBytes(vtkFieldData* data)
{
  auto copy = vtkSmartPointer<vtkFieldData>::New();
  for (int k = 0; k < data->GetNumberOfArrays(); ++k) // (in order, so the file's order is kept)
  {
    vtkAbstractArray* array = data->GetAbstractArray(k);
    auto text = vtkStringArray::SafeDownCast(array);
    if (!text)
    {
      copy->AddArray(array);
      continue;
    }
    vtkNew<vtkUnsignedCharArray> bytes;
    bytes->SetName(text->GetName());
    for (vtkIdType i = 0; i < text->GetNumberOfValues(); ++i)
    {
      for (unsigned char c : text->GetValue(i))
      {
        bytes->InsertNextValue(c);
      }
      bytes->InsertNextValue(0);
    }
    copy->AddArray(bytes);
  }
  return copy;
}
}

//------------------------------------------------------------------------------
int vtkTetMeshWriterFactory::Write(vtkAlgorithm* writer)
{
  if (auto xml = vtkXMLWriter::SafeDownCast(writer)) // .vtu, or .pvtu (crystalmesh-mpi)
  {
    vtkDataObject* input = xml->GetInputDataObject(0, 0);
    if (!input)
    {
      return xml->Write(); // (reports the missing input)
    }
    vtkSmartPointer<vtkDataObject> portable;
    portable.TakeReference(input->NewInstance());
    portable->ShallowCopy(input);
    portable->SetFieldData(TextAsBytes(input->GetFieldData()));
    xml->SetInputDataObject(portable);
    const int written = xml->Write();
    xml->SetInputDataObject(input);
    return written;
  }
  auto solver = vtkTetMeshWriter::SafeDownCast(writer);
  return solver ? solver->Write() : 0;
}

//------------------------------------------------------------------------------
const char* vtkTetMeshWriterFactory::GetFormat(const char* fileName)
{
  const Format* format = Find(fileName);
  return format ? format->Extension : "";
}

//------------------------------------------------------------------------------
const char* vtkTetMeshWriterFactory::GetFormatList()
{
  return ".vtu (VTK), .msh (Gmsh 4.1), .mesh (Medit), .node (TetGen .node/.ele/.face) or .inp "
         "(Abaqus)";
}

//------------------------------------------------------------------------------
void vtkTetMeshWriterFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Formats: " << GetFormatList() << "\n";
}
