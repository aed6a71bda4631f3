#include "compensim/quantities.h"

#include "compensim/accuracy_limit.h"

namespace compensim {

bool has_bound(const QuantityInfo& quantity) {
  return is_bounded_quantity(quantity.name);
}

}  // namespace compensim
