#include "report/images.hpp"

#include "report/heatmap.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace clusterlab {
namespace {

constexpr const char* kFont = "DejaVuSans";

OIIO::ImageBuf toBuf(const Image& image)
{
  OIIO::ImageBuf buf(OIIO::ImageSpec(int(image.width), int(image.height), 3, OIIO::TypeDesc::FLOAT));
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.rgb.data());
  return buf;
}

Image fromBuf(const OIIO::ImageBuf& buf)
{
  Image image(uint32_t(buf.spec().width), uint32_t(buf.spec().height));
  buf.get_pixels(OIIO::ROI(0, buf.spec().width, 0, buf.spec().height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT,
                 image.rgb.data());
  return image;
}

// Text on an image, when its baseline is inside the image (OpenImageIO
// asserts on text entirely outside); without the font the image stays
// unlabelled.
void label(OIIO::ImageBuf& buf, int x, int y, const std::string& text, int size, float grey = 1.0f)
{
  if(text.empty() || x < 0 || x >= buf.spec().width || y - size < 0 || y >= buf.spec().height)
    return;
  const float colour[3]{grey, grey, grey};
  OIIO::ImageBufAlgo::render_text(buf, x, y, text, size, kFont, colour);
}

std::string number(float v)
{
  char s[32];
  std::snprintf(s, sizeof(s), "%.3g", double(v));
  return s;
}

}  // namespace

Image aoImage(const std::vector<float>& ao, const std::vector<bool>& hit, uint32_t width, uint32_t height)
{
  Image image(width, height);
  for(size_t p = 0; p < size_t(width) * height; ++p)
  {
    const float g = hit[p] ? 0.1f + 0.9f * ao[p] : 0.0f;
    std::fill_n(&image.rgb[p * 3], 3, g);
  }
  return image;
}

Image clusterImage(const std::vector<uint32_t>& clusterOfPixel, const std::vector<float>& ao, uint32_t width,
                   uint32_t height)
{
  Image image(width, height);
  for(size_t p = 0; p < size_t(width) * height; ++p)
  {
    if(clusterOfPixel[p] == ~0u)
      continue;
    const Rgb   c     = clusterColour(clusterOfPixel[p]);
    const float shade = 0.35f + 0.65f * ao[p];
    for(int k = 0; k < 3; ++k)
      image.rgb[p * 3 + size_t(k)] = c[size_t(k)] * shade;
  }
  return image;
}

Image heatmapImage(const std::vector<float>& values, uint32_t width, uint32_t height, float maxValue,
                   const std::string& title)
{
  const uint32_t barHeight = std::max(28u, height / 12);
  Image          image(width, height + barHeight, 0.08f);
  const float    scale = maxValue > 0 ? 1.0f / maxValue : 0.0f;
  for(uint32_t y = 0; y < height; ++y)
    for(uint32_t x = 0; x < width; ++x)
    {
      const Rgb c = heatColour(values[size_t(y) * width + x] * scale);
      std::copy(c.begin(), c.end(), image.at(x, y));
    }
  // The colour bar, with its scale: 0, the middle and the maximum.
  const uint32_t margin = width / 20, barTop = height + barHeight / 6, barBottom = height + barHeight / 2;
  for(uint32_t x = margin; x + margin < width; ++x)
  {
    const Rgb c = heatColour(float(x - margin) / float(std::max(1u, width - 2 * margin - 1)));
    for(uint32_t y = barTop; y < barBottom; ++y)
      std::copy(c.begin(), c.end(), image.at(x, y));
  }
  OIIO::ImageBuf buf      = toBuf(image);
  const int      fontSize = int(std::max(10u, barHeight / 3));
  const int      textY    = int(height + barHeight - 3);
  label(buf, int(margin), textY, "0", fontSize);
  label(buf, int(width / 2) - fontSize, textY, number(maxValue / 2), fontSize);
  label(buf, int(width - margin) - 3 * fontSize, textY, number(maxValue), fontSize);
  label(buf, 6, fontSize + 4, title, fontSize + 2);
  return fromBuf(buf);
}

Image comparisonSheet(const std::vector<SheetRow>& rows, const std::vector<std::string>& columnTitles)
{
  uint32_t cellW = 0, cellH = 0, columns = 0;
  for(const SheetRow& r : rows)
  {
    columns = std::max(columns, uint32_t(r.images.size()));
    for(const Image& i : r.images)
      cellW = std::max(cellW, i.width), cellH = std::max(cellH, i.height);
  }
  // Rows are as tall as their images or their caption lines, whichever is more.
  for(const SheetRow& r : rows)
    cellH = std::max(cellH, 40u + 24u * uint32_t(std::count(r.label.begin(), r.label.end(), '\n') + 1));
  const uint32_t labelW = 220, titleH = 36, gap = 6;
  Image          sheet(labelW + columns * (cellW + gap), titleH + uint32_t(rows.size()) * (cellH + gap), 0.15f);
  for(size_t r = 0; r < rows.size(); ++r)
    for(size_t c = 0; c < rows[r].images.size(); ++c)
    {
      const Image&   cell = rows[r].images[c];
      const uint32_t x0 = labelW + uint32_t(c) * (cellW + gap), y0 = titleH + uint32_t(r) * (cellH + gap);
      for(uint32_t y = 0; y < cell.height; ++y)
        std::copy_n(&cell.rgb[size_t(y) * cell.width * 3], size_t(cell.width) * 3, sheet.at(x0, y0 + y));
    }
  OIIO::ImageBuf buf = toBuf(sheet);
  for(size_t c = 0; c < columnTitles.size(); ++c)
    label(buf, int(labelW + uint32_t(c) * (cellW + gap)) + 8, 26, columnTitles[c], 22);
  for(size_t r = 0; r < rows.size(); ++r)
  {
    const int y     = int(titleH + uint32_t(r) * (cellH + gap)) + 30;
    size_t    start = 0;
    int       line  = 0;
    while(start <= rows[r].label.size())
    {
      const size_t end = rows[r].label.find('\n', start);
      label(buf, 8, y + 24 * line, rows[r].label.substr(start, end - start), line == 0 ? 22 : 16);
      ++line;
      if(end == std::string::npos)
        break;
      start = end + 1;
    }
  }
  return fromBuf(buf);
}

void writePng(const std::string& path, const Image& image)
{
  OIIO::ImageBuf buf = toBuf(image);
  if(!buf.write(path, OIIO::TypeDesc::UINT8))
    throw std::runtime_error(path + ": cannot write: " + buf.geterror());
}

void writeExr(const std::string& path, const std::vector<float>& values, uint32_t width, uint32_t height)
{
  OIIO::ImageSpec spec(int(width), int(height), 1, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"Y"};
  OIIO::ImageBuf buf(spec);
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, values.data());
  if(!buf.write(path, OIIO::TypeDesc::FLOAT))
    throw std::runtime_error(path + ": cannot write: " + buf.geterror());
}

bool readImageInfo(const std::string& path, uint32_t& width, uint32_t& height, bool& varies)
{
  OIIO::ImageBuf buf(path);
  if(!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    return false;
  width                                      = uint32_t(buf.spec().width);
  height                                     = uint32_t(buf.spec().height);
  const OIIO::ImageBufAlgo::PixelStats stats = OIIO::ImageBufAlgo::computePixelStats(buf);
  varies                                     = false;
  for(size_t c = 0; c < stats.min.size(); ++c)
    varies |= stats.min[c] != stats.max[c];
  return true;
}

}  // namespace clusterlab
