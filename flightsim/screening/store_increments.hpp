// Store aerodynamic increments on a clean-aircraft AeroModel. A loadout's increment is the one
// given for exactly its set of stores when the file has it ("given"); otherwise the sum of the
// single-store increments of its stores (superposition, "estimated": interference between
// stores is not in it); a store with no increment data adds nothing and is named in `missing`.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/aero_model.hpp"
#include "flightsim/screening/screening_spec.hpp"

namespace vft::flightsim::screening {

// The increment of one loadout at one alpha.
struct IncrementValues {
  double dCX = 0, dCZ = 0, dCm = 0, dCY0 = 0, dCl0 = 0, dCn0 = 0;
  double dCY_beta = 0, dCl_beta = 0, dCn_beta = 0;  // per rad
};

// Which increments make up a loadout's, and how it was obtained.
struct LoadoutIncrement {
  std::vector<const StoreIncrement*> parts;  // borrowed from the spec
  std::string basis;                         // "clean", "given", "estimated", "none"
  std::vector<std::string> missing;          // "5=tank_300gal": stores without data
  // The sum of the parts on the union of their alpha breakpoints (exact: a sum of piecewise
  // linear functions is linear between the union's breakpoints, and constant beyond its ends):
  // one breakpoint search per evaluation whatever the number of parts.
  std::vector<double> grid_rad;
  std::vector<IncrementValues> grid_values;
  IncrementValues at(double alpha_rad) const;
  bool estimated() const { return basis == "estimated"; }
};

LoadoutIncrement loadout_increment(const std::vector<StoreIncrement>& increments,
                                   const Loadout& loadout);

// The values of one increment table at alpha (linear, held beyond the ends).
IncrementValues increment_at(const StoreIncrement& inc, double alpha_rad);

// A source of store increments other than the loadout matrix file's tables, built by the caller
// and handed in through ScreeningModels: `vft screen` builds one from the store increments of a
// surrogate model file (`[aero] increments`), since flightsim never reads surrogate or database
// files. Called from the screening's threads: implementations must be thread-safe (const).
struct SourcedIncrement {
  std::shared_ptr<const AeroModel> increment;  // its coefficients are increments; null: none
  std::string basis;                 // "clean", "measured", "estimated" (superposition), "none"
  std::vector<std::string> missing;  // "5=tank_300gal": stores without data
  std::string description;           // what it is made of, for the model's name
};

class StoreIncrementSource {
 public:
  virtual ~StoreIncrementSource() = default;
  virtual std::string description() const = 0;  // e.g. the model file
  virtual SourcedIncrement loadout_increment(const Loadout& loadout) const = 0;
};

// The clean model plus an increment model: coefficients and Jacobians summed (the increment's
// coefficients are about the clean model's moment reference: the source's job).
class SummedAero final : public AeroModel {
 public:
  SummedAero(std::shared_ptr<const AeroModel> clean, SourcedIncrement increment);
  std::string name() const override;
  ReferenceGeometry reference() const override { return clean_->reference(); }
  AeroCoefficients evaluate(const AeroInput& in) const override;
  AeroJacobian jacobian(const AeroInput& in) const override;

 private:
  std::shared_ptr<const AeroModel> clean_;
  SourcedIncrement increment_;
};

// The clean model plus a loadout's increment: dCX, dCZ, dCm, dCY0, dCl0, dCn0 added as they
// are, the derivative increments times beta (about the clean model's moment reference).
class IncrementedAero final : public AeroModel {
 public:
  IncrementedAero(std::shared_ptr<const AeroModel> clean, LoadoutIncrement increment);
  std::string name() const override;
  ReferenceGeometry reference() const override { return clean_->reference(); }
  AeroCoefficients evaluate(const AeroInput& in) const override;
  AeroJacobian jacobian(const AeroInput& in) const override;

 private:
  std::shared_ptr<const AeroModel> clean_;
  LoadoutIncrement increment_;
};

}  // namespace vft::flightsim::screening
