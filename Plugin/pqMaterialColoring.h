// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class pqMaterialColoring
 * @brief The GUI's colouring of a multi-material mesh: by `Material`, one
 * colour per label.
 *
 * ParaView colours an integer cell array with a continuous map, and turns a
 * map categorical only when the user asks in the Color Map Editor (which
 * then annotates the values it finds). This auto-start does that for a
 * CrystalMesh mesh with several materials (its field data has
 * `MaterialLabels`): when a representation coloured by the cell array
 * `Material` gets its data, the `Material` map becomes categorical
 * (Interpret Values As Categories), one annotation per label present, with
 * a qualitative preset's colours. A map the user has annotated is left
 * alone; one this class annotated gains the labels new data brings.
 * Client side only; the data and pvpython are not touched.
 */
#ifndef pqMaterialColoring_h
#define pqMaterialColoring_h

#include <QObject>
#include <QPointer>
#include <QStringList>

#include <map>

class pqDataRepresentation;
class pqRepresentation;
class vtkSMProxy;

class pqMaterialColoring : public QObject
{
  Q_OBJECT

public:
  pqMaterialColoring(QObject* parent = nullptr);
  ~pqMaterialColoring() override;

  void startup();
  void shutdown();

private Q_SLOTS:
  void representationAdded(pqRepresentation* representation);
  void update(pqDataRepresentation* representation);

private:
  // The annotations this class gave each map, so that it knows the ones it
  // may still change.
  std::map<vtkSMProxy*, QStringList> Given;
};

#endif
