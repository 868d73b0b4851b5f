#include "internal_load.hpp"

namespace coop::sim {

InternalLoad internalLoad(const Wrench& hand1, const Wrench& hand2, const Mat3<double>& w_R_obj) {
  InternalLoad load;
  const Vec3<double> line = hand2.at - hand1.at;
  const double length = line.norm();
  if (length > 1e-9) load.tension = (hand2.force - hand1.force).dot(line / length) / 2.0;
  load.moment = w_R_obj.transpose() * ((hand1.moment - hand2.moment) / 2.0);
  return load;
}

}  // namespace coop::sim
