// SPDX-License-Identifier: BSD-3-Clause
#include "pqMaterialColoring.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqServerManagerModel.h"
#include "vtkAbstractArray.h"
#include "vtkDataObject.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVProminentValuesInformation.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMTransferFunctionProxy.h"
#include "vtkVariant.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace
{
// Nine well separated colours; more labels than that repeat them.
constexpr const char* Preset = "Brewer Qualitative Set1";

// Value and text per label: those of `values` and those already in
// `given` (the map is shared by every representation coloured by Material,
// a clip among them, which may hold fewer labels), in increasing order, so
// a label's colour does not depend on the order they were found in.
QStringList Annotations(vtkAbstractArray* values, const QStringList& given)
{
  std::vector<double> sorted;
  for (vtkIdType i = 0; values && i < values->GetNumberOfTuples(); ++i)
  {
    sorted.push_back(values->GetVariantValue(i).ToDouble());
  }
  for (int i = 0; i < given.size(); i += 2)
  {
    sorted.push_back(given[i].toDouble());
  }
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  QStringList list;
  for (double v : sorted)
  {
    const QString label = QString::number(v, 'g', 17);
    list << label << label;
  }
  return list;
}

QStringList Current(vtkSMProxy* lut)
{
  QStringList list;
  vtkSMPropertyHelper annotations(lut, "Annotations");
  for (unsigned int i = 0; i < annotations.GetNumberOfElements(); ++i)
  {
    list << annotations.GetAsString(i);
  }
  return list;
}
}

//------------------------------------------------------------------------------
pqMaterialColoring::pqMaterialColoring(QObject* parent)
  : QObject(parent)
{
}

//------------------------------------------------------------------------------
pqMaterialColoring::~pqMaterialColoring() = default;

//------------------------------------------------------------------------------
void pqMaterialColoring::startup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::representationAdded, this,
    &pqMaterialColoring::representationAdded);
  for (pqDataRepresentation* r : model->findItems<pqDataRepresentation*>())
  {
    this->representationAdded(r);
  }
}

//------------------------------------------------------------------------------
void pqMaterialColoring::shutdown()
{
  this->Given.clear();
}

//------------------------------------------------------------------------------
void pqMaterialColoring::representationAdded(pqRepresentation* representation)
{
  auto* r = qobject_cast<pqDataRepresentation*>(representation);
  if (!r)
  {
    return;
  }
  QPointer<pqDataRepresentation> guarded(r);
  auto update = [this, guarded]() {
    if (guarded)
    {
      this->update(guarded);
    }
  };
  QObject::connect(r, &pqDataRepresentation::dataUpdated, this, update);
  QObject::connect(r, &pqDataRepresentation::colorArrayNameModified, this, update);
  QObject::connect(r, &pqDataRepresentation::colorTransferFunctionModified, this, update);
}

//------------------------------------------------------------------------------
void pqMaterialColoring::update(pqDataRepresentation* representation)
{
  vtkSMProxy* proxy = representation->getProxy();
  if (!proxy->GetProperty("ColorArrayName") || !proxy->GetProperty("LookupTable") ||
    !vtkSMPVRepresentationProxy::GetUsingScalarColoring(proxy))
  {
    return;
  }
  vtkSMPropertyHelper color(proxy, "ColorArrayName");
  const char* name = color.GetInputArrayNameToProcess();
  if (color.GetInputArrayAssociation() != vtkDataObject::FIELD_ASSOCIATION_CELLS || !name ||
    std::strcmp(name, "Material") != 0)
  {
    return;
  }
  // Only a CrystalMesh mesh of several materials (or what a filter made of
  // one, as field data passes through): another Material array may not be
  // labels.
  vtkPVDataInformation* info = representation->getInputDataInformation();
  if (!info || !info->GetArrayInformation("MaterialLabels", vtkDataObject::FIELD))
  {
    return;
  }
  vtkSMProxy* lut = vtkSMPropertyHelper(proxy, "LookupTable").GetAsProxy();
  if (!lut || !lut->GetProperty("Annotations") || !lut->GetProperty("AnnotationsInitialized"))
  {
    return;
  }
  const auto given = this->Given.find(lut);
  const bool ours = given != this->Given.end() && given->second == Current(lut);
  if (vtkSMPropertyHelper(lut, "AnnotationsInitialized").GetAsInt() && !ours)
  {
    return; // the user's (or a state file's) annotations
  }
  // Every label present, counted exactly (no sampling, no share too small):
  // a material of one tet gets its colour too.
  vtkPVProminentValuesInformation* values =
    vtkSMPVRepresentationProxy::GetProminentValuesInformationForColorArray(proxy, 0.0, 0.0, true);
  vtkAbstractArray* labels = values ? values->GetProminentComponentValues(0) : nullptr;
  if (!labels || labels->GetNumberOfTuples() == 0)
  {
    return; // too many distinct labels to list: the continuous map stays
  }
  const QStringList annotations = Annotations(labels, ours ? given->second : QStringList());
  if (ours && annotations == given->second)
  {
    return;
  }
  if (!ours)
  {
    vtkSMTransferFunctionProxy::ApplyPreset(lut, Preset, true); // (keeps the range)
  }
  vtkSMPropertyHelper(lut, "IndexedLookup").Set(1);
  vtkSMPropertyHelper list(lut, "Annotations");
  list.SetNumberOfElements(static_cast<unsigned int>(annotations.size()));
  for (int i = 0; i < annotations.size(); ++i)
  {
    list.Set(static_cast<unsigned int>(i), annotations[i].toUtf8().constData());
  }
  vtkSMPropertyHelper(lut, "AnnotationsInitialized").Set(1);
  // A categorical map is not rescaled on Apply; its range still shows if
  // the user turns categories off, so it spans the labels.
  vtkSMTransferFunctionProxy::RescaleTransferFunction(
    lut, annotations.front().toDouble(), annotations.back().toDouble());
  lut->UpdateVTKObjects();
  this->Given[lut] = annotations;
  representation->renderViewEventually();
}
