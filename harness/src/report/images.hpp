// Images: renders of the traced buffers, heatmaps with a colour bar and their
// scale in numbers, and the comparison sheet. images.cpp is the one file that
// includes OpenImageIO.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab {

// Where a label was drawn: its text's extent as OpenImageIO measured it,
// pixels [x0, x1) x [y0, y1) of the image. Kept with the image so that a
// test can check that no label runs off it.
struct TextBox
{
  int         x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::string text;
};

// RGB, 3 floats per pixel in [0, 1], rows top to bottom, with the labels
// drawn on it.
struct Image
{
  uint32_t             width = 0, height = 0;
  std::vector<float>   rgb;
  std::vector<TextBox> labels;

  Image() = default;
  Image(uint32_t w, uint32_t h, float fill = 0.0f) : width(w), height(h), rgb(size_t(w) * h * 3, fill) {}
  float* at(uint32_t x, uint32_t y) { return &rgb[(size_t(y) * width + x) * 3]; }
};

// Grey ambient occlusion (1 = open); misses are black.
Image aoImage(const std::vector<float>& ao, const std::vector<bool>& hit, uint32_t width, uint32_t height);
// The same framed as a heatmap is: a title above, a grey scale from 0
// (closed) to 1 (open) below (ao.png).
Image aoPicture(const std::vector<float>& ao, const std::vector<bool>& hit, uint32_t width, uint32_t height);
// One colour per cluster, shaded by the ambient occlusion.
Image clusterImage(const std::vector<uint32_t>& clusterOfPixel, const std::vector<float>& ao, uint32_t width,
                   uint32_t height);
// The scale of a heatmap: values from 0 to `max` span the colour map
// (report/heatmap.hpp), larger ones show its top colour.
struct HeatScale
{
  float       max = 1.0f;
  std::string unit;      // on the bar, after the top value: "boxes per ray", "cycles"
  std::string clipNote;  // why the top is where it is, said when a value lies above it
};
// A heatmap of `values`: `title` in a strip above the image, the colour bar
// and its scale (0, the middle, the top with its unit) in a strip below.
// When a value exceeds the top, the top reads ">= top" (OpenImageIO 2.4 draws no "≥"), an arrow ends the
// bar and a line says so with the clip note. Every label is measured and
// shrunk (to 8 px at the least) to fit the image, or left out.
Image heatmapImage(const std::vector<float>& values, uint32_t width, uint32_t height, const HeatScale& scale,
                   const std::string& title);
// The height of a framed picture (heatmap, titled image, blank cell) of
// content `height` pixels tall: a title strip above, a bar strip below.
uint32_t framedHeight(uint32_t height);
// `content` with `title` in a strip above it and an empty strip below, the
// size of a heatmap of the same content size (the clusters picture).
Image titledImage(const Image& content, const std::string& title);
// A cell of a heatmap's size with `text` in its middle, for what a row does
// not have ("n/a: flat has no clusters").
Image blankCell(uint32_t width, uint32_t height, const std::string& text);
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
