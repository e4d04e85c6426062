// Fitting data from the aero database: the current ok static results of the selected
// configurations become StaticPoints (alpha, beta, Mach and the configuration's deflections as
// inputs, body-axis CX..Cn of the selected component), the dynamic derivatives of current ok
// forced-oscillation runs become DerivativePoints ("Cm_q+Cm_alphadot" -> dCm/dq_hat: the name's
// part before '+' is <coefficient>_<p|q|r>).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "db/query.hpp"
#include "surrogate/fit.hpp"

namespace vft::surrogate {

struct DatabaseData {
  Dataset data;
  ReferenceGeometry reference;  // of the first static point
  // Names that are not <C>_<p|q|r>... (C one of the six body-axis coefficients, or CL and CD,
  // which become CZ and, with both, CX at the run's alpha).
  std::size_t skipped_derivatives = 0;
  std::string description;  // the selection, for the model file
};

// vft::InputError (file = the database) when nothing is selected or a deflection's surface is
// not one vft knows (elevator, aileron, rudder, leading_edge_flap, trailing_edge_flap,
// speedbrake).
DatabaseData dataset_from_database(db::Database& database, db::QueryFilter filter);

// A configuration name of the database and its stores ("station=store", sorted; empty for the
// clean aircraft), for fitting store increments (surrogate/store_increments.hpp).
struct StoreConfiguration {
  std::string aircraft;
  std::string name;
  std::vector<std::string> stores;
};
// Every configuration name (of `aircraft` when given) with current ok static results, by
// aircraft and name. vft::InputError (file = the database) when the rows of one name carry
// different stores (the name does not identify a store set).
std::vector<StoreConfiguration> store_configurations(db::Database& database,
                                                     const std::optional<std::string>& aircraft);

// The mirror image of every point with beta != 0 for a symmetric configuration (beta, p, r,
// aileron, rudder change sign; so do CY, Cl, Cn).
void add_mirror_images(Dataset& data);

}  // namespace vft::surrogate
