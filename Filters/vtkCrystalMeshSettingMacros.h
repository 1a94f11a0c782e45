// SPDX-License-Identifier: BSD-3-Clause
// Set/Get methods for the fields of a filter's Settings (a struct of
// Core/Settings.h, where every default is defined once): the same methods
// vtkSetMacro, vtkSetClampMacro and vtkSetVector2Macro make for a member of
// the filter itself, so the wrapping and ParaView's XML see no difference.
#ifndef vtkCrystalMeshSettingMacros_h
#define vtkCrystalMeshSettingMacros_h

#include "vtkSetGet.h"

/** Set/Get of `this->Settings.field` as property `name`. */
#define vtkCrystalMeshSettingMacro(name, type, field)                                              \
  virtual void Set##name(type _arg)                                                                \
  {                                                                                                \
    if (this->Settings.field != _arg)                                                              \
    {                                                                                              \
      this->Settings.field = _arg;                                                                 \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  virtual type Get##name() { return this->Settings.field; }

/** The same, values clamped to [min, max] as vtkSetClampMacro does. */
#define vtkCrystalMeshClampedSettingMacro(name, type, field, min, max)                             \
  virtual void Set##name(type _arg)                                                                \
  {                                                                                                \
    const type value = _arg < min ? min : (_arg > max ? max : _arg);                               \
    if (this->Settings.field != value)                                                             \
    {                                                                                              \
      this->Settings.field = value;                                                                \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  virtual type Get##name##MinValue() { return min; }                                               \
  virtual type Get##name##MaxValue() { return max; }                                               \
  virtual type Get##name() { return this->Settings.field; }

/** A two-value field (type field[2]), as vtkSetVector2Macro and vtkGetVector2Macro. */
#define vtkCrystalMeshSettingVector2Macro(name, type, field)                                       \
  virtual void Set##name(type _arg1, type _arg2)                                                   \
  {                                                                                                \
    if (this->Settings.field[0] != _arg1 || this->Settings.field[1] != _arg2)                      \
    {                                                                                              \
      this->Settings.field[0] = _arg1;                                                             \
      this->Settings.field[1] = _arg2;                                                             \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  void Set##name(const type _arg[2]) { this->Set##name(_arg[0], _arg[1]); }                        \
  virtual type* Get##name() VTK_SIZEHINT(2) { return this->Settings.field; }                       \
  VTK_WRAPEXCLUDE                                                                                  \
  virtual void Get##name(type _arg[2])                                                             \
  {                                                                                                \
    _arg[0] = this->Settings.field[0];                                                             \
    _arg[1] = this->Settings.field[1];                                                             \
  }

#endif
