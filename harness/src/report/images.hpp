// Images: renders of the traced buffers, heatmaps with a colour bar and their
// scale in numbers, and the comparison sheet. images.cpp is the one file that
// includes OpenImageIO.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab {

// RGB, 3 floats per pixel in [0, 1], rows top to bottom.
struct Image
{
  uint32_t           width = 0, height = 0;
  std::vector<float> rgb;

  Image() = default;
  Image(uint32_t w, uint32_t h, float fill = 0.0f) : width(w), height(h), rgb(size_t(w) * h * 3, fill) {}
  float* at(uint32_t x, uint32_t y) { return &rgb[(size_t(y) * width + x) * 3]; }
};

// Grey ambient occlusion (1 = open); misses are black.
Image aoImage(const std::vector<float>& ao, const std::vector<bool>& hit, uint32_t width, uint32_t height);
// One colour per cluster, shaded by the ambient occlusion.
Image clusterImage(const std::vector<uint32_t>& clusterOfPixel, const std::vector<float>& ao, uint32_t width,
                   uint32_t height);
// A heatmap of `values` on [0, maxValue] with a colour bar below, labelled
// with `title` and the scale's numbers.
Image heatmapImage(const std::vector<float>& values, uint32_t width, uint32_t height, float maxValue,
                   const std::string& title);
// Rows of images with a label each and column titles on top.
struct SheetRow
{
  std::string        label;
  std::vector<Image> images;
};
Image comparisonSheet(const std::vector<SheetRow>& rows, const std::vector<std::string>& columnTitles);

// PNG (8-bit) of an image; EXR (32-bit float, one channel "Y") of raw values.
// Throw std::runtime_error on failure.
void writePng(const std::string& path, const Image& image);
void writeExr(const std::string& path, const std::vector<float>& values, uint32_t width, uint32_t height);

// Reads an image's size and whether its pixels vary (for tests).
bool readImageInfo(const std::string& path, uint32_t& width, uint32_t& height, bool& varies);

}  // namespace clusterlab
