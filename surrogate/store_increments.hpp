// Store configurations as increments over the clean aircraft (docs/surrogate.md, "Store
// increments"). Each store configuration of the database gets an increment model: B-splines
// fitted to (the configuration's coefficients - the clean model's) at the configuration's data
// points, over the variables its data actually vary along (at least three distinct values;
// alpha with two is kept, linear), since store configurations are usually computed on a thinner
// grid than the clean aircraft. A loadout is evaluated as the clean model plus
//   - the increment of exactly its set of stores when that configuration was fitted ("measured"),
//   - otherwise the sum of the single-store increments of its stores (superposition, no
//     interference between stores: "estimated"); a store with no single-store increment adds
//     nothing and is listed as missing ("none" when no store has one).
// Stores are matched as "station=store"; fuel fractions are not part of the match.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "surrogate/fit.hpp"
#include "surrogate/model.hpp"

namespace vft::surrogate {

std::string store_key(std::string_view station, std::string_view store);  // "station=store"

enum class IncrementBasis { clean, measured, estimated, none };
std::string_view to_string(IncrementBasis b);  // "clean", "measured", "estimated", "none"

// Which increment models make up a loadout's increment.
struct IncrementSelection {
  IncrementBasis basis = IncrementBasis::clean;
  std::vector<std::size_t> parts;    // indices into the model's store_increments()
  std::vector<std::string> missing;  // stores without a single-store increment
  bool estimated() const { return basis == IncrementBasis::estimated; }
};

// `stores`: "station=store" keys (any order; duplicates are an error: std::invalid_argument).
IncrementSelection select_increments(const std::vector<StoreIncrementModel>& increments,
                                     std::vector<std::string> stores);

// The increment of one loadout alone (its coefficients are increments, about the clean model's
// reference): the sum of the selected increment models. For a clean model of another kind (the
// screening adds it to F-16 tables).
class LoadoutIncrementModel final : public AeroModel {
 public:
  // Keeps `clean` alive (the increments live in it).
  LoadoutIncrementModel(std::shared_ptr<const SurrogateAeroModel> clean,
                        const std::vector<std::string>& stores);
  std::string name() const override;
  ReferenceGeometry reference() const override { return clean_->reference(); }
  AeroCoefficients evaluate(const AeroInput& in) const override;
  AeroJacobian jacobian(const AeroInput& in) const override;
  const IncrementSelection& selection() const { return selection_; }
  std::string describe() const;  // "measured: two_tanks" / "estimated: 4=tank + 6=tank; missing"

 private:
  std::shared_ptr<const SurrogateAeroModel> clean_;
  IncrementSelection selection_;
};

// The clean model plus a loadout's increment: the loaded aircraft as a core AeroModel.
class LoadoutAeroModel final : public AeroModel {
 public:
  LoadoutAeroModel(std::shared_ptr<const SurrogateAeroModel> clean,
                   const std::vector<std::string>& stores);
  std::string name() const override;
  ReferenceGeometry reference() const override { return clean_->reference(); }
  AeroCoefficients evaluate(const AeroInput& in) const override;
  AeroJacobian jacobian(const AeroInput& in) const override;
  const IncrementSelection& selection() const { return increment_.selection(); }
  const LoadoutIncrementModel& increment() const { return increment_; }

 private:
  std::shared_ptr<const SurrogateAeroModel> clean_;
  LoadoutIncrementModel increment_;
};

// The data of an increment: each static point of the configuration minus the clean model at the
// same inputs, each derivative minus the clean model's derivative with respect to that rate.
// The clean model is evaluated clamped to its box (no warning).
Dataset increment_data(const SurrogateModel& clean, const Dataset& configuration);

// The increment's structure: one static term per coefficient over alpha and the inputs among
// beta, Mach and one deflection with at least three distinct values in `data` (fewer: the
// increment is constant along it, the mean of its data); a rate term S(alpha[, Mach]) per
// coefficient and rate with derivative points (alpha where they are at two alphas or more, Mach
// at three Machs or more; at one alpha and Mach the term is a constant). std::invalid_argument
// when the static points' alpha has fewer than two values or two deflections vary.
ModelSpec increment_spec(const Dataset& data, bool symmetric_configuration);

// Fits one configuration's increment. Symmetric (CY, Cl, Cn odd in beta, the data mirrored)
// unless `asymmetric` or the configuration has data at negative beta (then the data say what
// the sideslip does on both sides, as an asymmetric store needs).
StoreIncrementModel fit_store_increment(const SurrogateModel& clean, std::string configuration,
                                        std::vector<std::string> stores,
                                        const Dataset& configuration_data, bool asymmetric,
                                        const FitOptions& options, FitSummary* summary = nullptr);

}  // namespace vft::surrogate
