// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTetMeshFileWriter.h"

#include "vtkCrystalMeshDataSupport.h"
#include "vtkTetMeshWriter.h"
#include "vtkTetMeshWriterFactory.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"

#include <string>

vtkStandardNewMacro(vtkTetMeshFileWriter);

vtkTetMeshFileWriter::~vtkTetMeshFileWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkTetMeshFileWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
void vtkTetMeshFileWriter::WriteData()
{
  this->NumberOfBoundaryFaces = this->NumberOfBoundaryNodes = 0;
  vtkSmartPointer<vtkAlgorithm> writer =
    vtkSmartPointer<vtkAlgorithm>::Take(vtkTetMeshWriterFactory::NewWriter(this->FileName));
  if (!writer)
  {
    vtkErrorMacro("cannot write '" << (this->FileName ? this->FileName : "")
                                   << "': no format has its extension; use "
                                   << vtkTetMeshWriterFactory::GetFormatList());
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return;
  }
  // The format's errors become this writer's.
  std::string errors;
  vtkNew<vtkCallbackCommand> collect;
  collect->SetClientData(&errors);
  collect->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
    auto& into = *static_cast<std::string*>(client);
    into += (into.empty() ? "" : "; ") + crystalmesh::MessageText(data);
  });
  writer->AddObserver(vtkCommand::ErrorEvent, collect);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, vtkNew<vtkCallbackCommand>());
  writer->SetInputDataObject(0, this->GetInput());
  if (!vtkTetMeshWriterFactory::Write(writer) || !errors.empty())
  {
    vtkErrorMacro(<< (errors.empty() ? "writing '" + std::string(this->FileName) + "' failed" : errors));
    const unsigned long code = writer->GetErrorCode();
    this->SetErrorCode(code ? code : static_cast<unsigned long>(vtkErrorCode::UnknownError));
    return;
  }
  if (auto solver = vtkTetMeshWriter::SafeDownCast(writer))
  {
    this->NumberOfBoundaryFaces = solver->GetNumberOfBoundaryFaces();
    this->NumberOfBoundaryNodes = solver->GetNumberOfBoundaryNodes();
  }
}

//------------------------------------------------------------------------------
void vtkTetMeshFileWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "NumberOfBoundaryFaces: " << this->NumberOfBoundaryFaces << "\n";
  os << indent << "NumberOfBoundaryNodes: " << this->NumberOfBoundaryNodes << "\n";
}
