#pragma once

// The Forrestal plate's 6061-T6 as the material tests build it: the
// Mie-Grueneisen and shear modulus of prm/forrestal/common.prm (Steinberg,
// UCRL-MA-106439), perfect plasticity at Steinberg's Y0 = 0.29 GPa, and the
// block's pressure cutoff at 1.1 GPa.

#include <deal.II/base/parameter_handler.h>

#include <shism/material/material_model.h>

#include <memory>
#include <sstream>
#include <string>

inline std::unique_ptr<shism::MaterialModel>
plate_material(const std::string &name)
{
  dealii::ParameterHandler prm;
  shism::MaterialRegistry::declare_parameters(prm, "Model", "solid", "");
  std::istringstream in(R"(
set Model = solid
subsection Solid
  set Density           = 2703
  set Equation of state = mie gruneisen
  set Strength          = j2
  set Fracture          = pressure cutoff
  subsection Mie gruneisen
    set Bulk sound speed      = 5240
    set Hugoniot slope        = 1.40
    set Gruneisen coefficient = 1.97
  end
  subsection J2
    set Shear modulus = 27.6e9
    set Hardening     = perfect
    set Yield stress  = 0.29e9
  end
  subsection Pressure cutoff
    set Fracture pressure = 1.1e9
  end
end
)");
  prm.parse_input(in, name, "", true);
  return shism::MaterialRegistry::create(prm, "Model", {name, ""});
}
