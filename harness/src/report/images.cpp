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

constexpr const char* kFont        = "DejaVuSans";
constexpr int         kMinFontSize = 8;  // smaller is not read; such a label is left out

OIIO::ImageBuf toBuf(const Image& image)
{
  OIIO::ImageBuf buf(OIIO::ImageSpec(int(image.width), int(image.height), 3, OIIO::TypeDesc::FLOAT));
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.rgb.data());
  return buf;
}

enum class Align
{
  left,
  centre,
  right
};

// An image being labelled: text is measured before it is drawn, shrunk
// until it fits between `left` and `right` (and inside the image), and its
// box recorded. Without the font nothing is drawn.
class Canvas
{
public:
  explicit Canvas(const Image& image) : m_buf(toBuf(image)), m_labels(image.labels) {}

  // `x` is the left edge, the centre or the right edge of the text by
  // `align`; `y` its baseline. False when it cannot fit at kMinFontSize.
  bool text(int x, int y, const std::string& text, int size, Align align, int left, int right, float grey = 1.0f)
  {
    const OIIO::ROI& bounds = m_buf.roi();
    left = std::max(left, 0), right = std::min(right, bounds.xend);
    for(; size >= kMinFontSize && !text.empty(); --size)
    {
      const OIIO::ROI extent = OIIO::ImageBufAlgo::text_size(text, size, kFont);
      if(!extent.defined())
        return false;
      const int w = extent.width();
      if(w > right - left || y + extent.ybegin < 0 || y + extent.yend > bounds.yend)
        continue;
      int x0 = align == Align::left ? x : align == Align::centre ? x - w / 2 : x - w;
      x0     = std::clamp(x0, left, right - w);
      const float colour[3]{grey, grey, grey};
      OIIO::ImageBufAlgo::render_text(m_buf, x0 - extent.xbegin, y, text, size, kFont, colour);
      m_labels.push_back({x0, y + extent.ybegin, x0 + w, y + extent.yend, text});
      return true;
    }
    return false;
  }

  // The last drawn label's left and right edges.
  int lastLeft() const { return m_labels.back().x0; }
  int lastRight() const { return m_labels.back().x1; }

  Image image() const
  {
    Image image(uint32_t(m_buf.spec().width), uint32_t(m_buf.spec().height));
    m_buf.get_pixels(OIIO::ROI(0, m_buf.spec().width, 0, m_buf.spec().height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT,
                     image.rgb.data());
    image.labels = m_labels;
    return image;
  }

private:
  OIIO::ImageBuf       m_buf;
  std::vector<TextBox> m_labels;
};

// A scale's number as a person reads it: 3 significant digits, but whole
// numbers from 1000 up (5120, not 5.12e+03).
std::string scaleNumber(float v)
{
  char s[32];
  if(std::fabs(v) >= 1000.0f && std::fabs(v) < 1e7f)
    std::snprintf(s, sizeof(s), "%.0f", double(v));
  else
    std::snprintf(s, sizeof(s), "%.3g", double(v));
  return s;
}

// The frame around a picture: a title strip above it, a strip for the
// colour bar and its scale below it. Every framed cell has this size, so
// a sheet's rows line up.
struct Frame
{
  uint32_t title, bar;
};
Frame frameOf(uint32_t height)
{
  return {std::max(22u, height / 12), std::max(64u, height / 5)};
}

// `content` in its frame: a strip above for the title and one below for
// the colour bar, both empty.
Image framedPixels(const Image& content, Frame& frame)
{
  frame = frameOf(content.height);
  Image image(content.width, frame.title + content.height + frame.bar, 0.08f);
  for(uint32_t y = 0; y < content.height; ++y)
    std::copy_n(&content.rgb[size_t(y) * content.width * 3], size_t(content.width) * 3, image.at(0, frame.title + y));
  return image;
}

void drawTitle(Canvas& canvas, const std::string& title, uint32_t width, const Frame& frame)
{
  const int size = int(std::clamp(frame.title * 2 / 3, 10u, 18u));
  canvas.text(6, int(frame.title) - 6, title, size, Align::left, 6, int(width) - 6);
}

// `content` framed, `title` above it and a colour bar from `colour(0)` to
// `colour(1)` below it with 0, the middle and the top of `scale`; clipped:
// an arrow after the bar, ">=" before the top and a line saying what
// clipped. The pixels are drawn first, then every label on one canvas.
template <class Colour>
Image withColourBar(const Image& content, const std::string& title, const HeatScale& scale, bool clipped,
                    Colour&& colour)
{
  Frame          frame;
  Image          image = framedPixels(content, frame);
  const uint32_t width = content.width, height = content.height;
  const uint32_t margin = std::max(6u, width / 40), arrow = clipped ? std::max(6u, frame.bar / 6) : 0u;
  const uint32_t top = frame.title + height + frame.bar / 10, bottom = top + frame.bar / 4;
  const uint32_t left = margin, right = width > 2 * margin + arrow + 2 ? width - margin - arrow : left + 1;
  for(uint32_t x = left; x < right; ++x)
  {
    const Rgb c = colour(float(x - left) / float(std::max(1u, right - left - 1)));
    for(uint32_t y = top; y < bottom; ++y)
      std::copy(c.begin(), c.end(), image.at(x, y));
  }
  // The over-range arrow: a triangle of the top colour pointing right.
  const Rgb topColour = colour(1.0f);
  for(uint32_t x = right; x < right + arrow && x < width; ++x)
  {
    const uint32_t half = (bottom - top) / 2, reach = half * (right + arrow - x) / std::max(1u, arrow);
    for(uint32_t y = top + half - std::min(half, reach); y < top + half + std::min(half, reach); ++y)
      std::copy(topColour.begin(), topColour.end(), image.at(x, y));
  }
  Canvas labels(image);
  drawTitle(labels, title, width, frame);
  const int         size     = int(std::clamp(frame.bar / 4, 9u, 16u));
  const int         baseline = int(bottom) + size + 2;
  const int         w        = int(width);
  const std::string topText =
      (clipped ? ">= " : "") + scaleNumber(scale.max) + (scale.unit.empty() ? "" : " " + scale.unit);
  // The top first (it carries the unit), then 0 and the middle in the room
  // left, a letter's width apart: "4.5" a space from "9 boxes" reads 4.59.
  const int gap = size;
  const int topLeft =
      labels.text(int(right + arrow), baseline, topText, size, Align::right, w / 3, w) ? labels.lastLeft() - gap : w;
  const int zeroRight =
      labels.text(int(left), baseline, "0", size, Align::left, 0, topLeft) ? labels.lastRight() + gap : 0;
  labels.text(int(left + right) / 2, baseline, scaleNumber(scale.max / 2), size, Align::centre, zeroRight, topLeft);
  if(clipped)
  {
    const std::string above = "above " + scaleNumber(scale.max) + ": the top colour";
    if(scale.clipNote.empty() ||
       !labels.text(w / 2, baseline + size + 4, above + " (" + scale.clipNote + ")", size - 1, Align::centre, 0, w))
      labels.text(w / 2, baseline + size + 4, above, size - 1, Align::centre, 0, w);
  }
  return labels.image();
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

Image aoPicture(const std::vector<float>& ao, const std::vector<bool>& hit, uint32_t width, uint32_t height)
{
  HeatScale scale;
  scale.unit = "open";
  return withColourBar(aoImage(ao, hit, width, height), "ambient occlusion (black: no hit)", scale, false, [](float t) {
    const float g = 0.1f + 0.9f * t;
    return Rgb{g, g, g};
  });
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

uint32_t framedHeight(uint32_t height)
{
  const Frame f = frameOf(height);
  return f.title + height + f.bar;
}

Image titledImage(const Image& content, const std::string& title)
{
  Frame  frame;
  Canvas canvas(framedPixels(content, frame));
  drawTitle(canvas, title, content.width, frame);
  return canvas.image();
}

Image heatmapImage(const std::vector<float>& values, uint32_t width, uint32_t height, const HeatScale& scale,
                   const std::string& title)
{
  Image       content(width, height);
  const float toUnit  = scale.max > 0 ? 1.0f / scale.max : 0.0f;
  bool        clipped = false;
  for(uint32_t y = 0; y < height; ++y)
    for(uint32_t x = 0; x < width; ++x)
    {
      const float v = values[size_t(y) * width + x];
      clipped |= std::isfinite(v) && v > scale.max;
      const Rgb c = heatColour(v * toUnit);
      std::copy(c.begin(), c.end(), content.at(x, y));
    }
  return withColourBar(content, title, scale, clipped, [](float t) { return heatColour(t); });
}

Image blankCell(uint32_t width, uint32_t height, const std::string& text)
{
  const Frame frame = frameOf(height);
  Canvas      canvas{Image{width, frame.title + height + frame.bar, 0.08f}};
  canvas.text(int(width / 2), int(frame.title + height / 2), text, 18, Align::centre, 4, int(width) - 4, 0.7f);
  return canvas.image();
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
  const uint32_t labelW = 240, titleH = 36, gap = 6;
  Image          sheet(labelW + columns * (cellW + gap), titleH + uint32_t(rows.size()) * (cellH + gap), 0.15f);
  for(size_t r = 0; r < rows.size(); ++r)
    for(size_t c = 0; c < rows[r].images.size(); ++c)
    {
      const Image&   cell = rows[r].images[c];
      const uint32_t x0 = labelW + uint32_t(c) * (cellW + gap), y0 = titleH + uint32_t(r) * (cellH + gap);
      for(uint32_t y = 0; y < cell.height; ++y)
        std::copy_n(&cell.rgb[size_t(y) * cell.width * 3], size_t(cell.width) * 3, sheet.at(x0, y0 + y));
      for(TextBox box : cell.labels)
      {
        box.x0 += int(x0), box.x1 += int(x0), box.y0 += int(y0), box.y1 += int(y0);
        sheet.labels.push_back(box);
      }
    }
  Canvas canvas(sheet);
  for(size_t c = 0; c < columnTitles.size(); ++c)
  {
    const int x0 = int(labelW + uint32_t(c) * (cellW + gap));
    canvas.text(x0 + 8, 26, columnTitles[c], 22, Align::left, x0 + 4, x0 + int(cellW) - 4);
  }
  for(size_t r = 0; r < rows.size(); ++r)
  {
    const int y     = int(titleH + uint32_t(r) * (cellH + gap)) + 30;
    size_t    start = 0;
    int       line  = 0;
    while(start <= rows[r].label.size())
    {
      const size_t end = rows[r].label.find('\n', start);
      canvas.text(8, y + 24 * line, rows[r].label.substr(start, end - start), line == 0 ? 22 : 16, Align::left, 4,
                  int(labelW) - 4);
      ++line;
      if(end == std::string::npos)
        break;
      start = end + 1;
    }
  }
  return canvas.image();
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
