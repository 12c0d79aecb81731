#include "measure/timing_protocol.hpp"

namespace clusterlab {

std::vector<uint32_t> traceOrder(uint32_t targets, uint32_t repeat)
{
  std::vector<uint32_t> order;
  for(uint32_t i = 0; i < targets; ++i)
    order.push_back((i + repeat) % targets);
  return order;
}

}  // namespace clusterlab
