// images.hpp in a build without OpenImageIO (base/build_features.hpp):
// validateOptions refuses a run that asks for images before any work, so
// these throw only for a caller that skipped it.
#include "report/images.hpp"

#include "base/build_features.hpp"

#include <stdexcept>

namespace clusterlab {
namespace {

[[noreturn]] void unavailable()
{
  throw std::runtime_error(kImagesNotBuilt);
}

}  // namespace

Image aoImage(const std::vector<float>&, const std::vector<bool>&, uint32_t, uint32_t)
{
  unavailable();
}

Image aoPicture(const std::vector<float>&, const std::vector<bool>&, uint32_t, uint32_t)
{
  unavailable();
}

Image clusterImage(const std::vector<uint32_t>&, const std::vector<float>&, uint32_t, uint32_t)
{
  unavailable();
}

Image heatmapImage(const std::vector<float>&, uint32_t, uint32_t, const HeatScale&, const std::string&)
{
  unavailable();
}

uint32_t framedHeight(uint32_t)
{
  unavailable();
}

Image titledImage(const Image&, const std::string&)
{
  unavailable();
}

Image blankCell(uint32_t, uint32_t, const std::string&)
{
  unavailable();
}

Image comparisonSheet(const std::vector<SheetRow>&, const std::vector<std::string>&)
{
  unavailable();
}

void writePng(const std::string&, const Image&)
{
  unavailable();
}

void writeExr(const std::string&, const std::vector<float>&, uint32_t, uint32_t)
{
  unavailable();
}

bool readImageInfo(const std::string&, uint32_t&, uint32_t&, bool&)
{
  unavailable();
}

}  // namespace clusterlab
