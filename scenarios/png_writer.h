#pragma once
// A small, fast PNG encoder on libdeflate for the dataset's images (scenarios/dataset_formats.h).
//
// What it writes: a PNG signature, IHDR, one IDAT holding one zlib stream, and IEND (CRCs by
// libdeflate_crc32); no interlace, no ancillary chunks.
//   encodePng           rows unfiltered (or all with the Sub filter: each byte minus the byte one
//                       pixel to its left), compressed by libdeflate_zlib_compress. For photos,
//                       depth, disparity. Unfiltered is the default: on rendered 640x480 frames
//                       libdeflate then runs about 15 % faster than on Sub-filtered rows and the
//                       colour files come out about 10 % smaller (LZ77 finds the repeated spans of
//                       flat shading and texture directly); against OpenCV's libpng at level 1
//                       (Sub, Z_FILTERED) about twice as fast for colour.
//   encodePngRunLength  rows unfiltered, deflated with fixed Huffman codes and matches at distance
//                       1 and 2 only (runs of one byte or one 16-bit sample). For instance masks:
//                       long runs of one id; several times faster than any general compressor on
//                       them and smaller than zlib's Z_RLE; poor on anything else.
//
// Supported images (anything else throws std::invalid_argument):
//   CV_8UC3   BGR, written as 8-bit RGB (colour type 2), as cv::imwrite would
//   CV_8UC1   8-bit grey (colour type 0)
//   CV_16UC1  16-bit grey (colour type 0, big-endian samples, as PNG requires)
// The decoded pixels (cv::imread(..., cv::IMREAD_UNCHANGED)) equal the input exactly.

#include <string>

#include <opencv2/core.hpp>

namespace followsim {

// libdeflate level 1 (its fastest) unless told otherwise; 0 stores without compression, 12 is
// the smallest and slowest.
inline constexpr int kPngDefaultLevel = 1;

// The PNG file's bytes. Thread-safe: each thread keeps its own libdeflate compressor.
enum class PngFilter { kNone, kSub };
std::string encodePng(const cv::Mat& image, int level = kPngDefaultLevel, PngFilter filter = PngFilter::kNone);
// The PNG file's bytes, run-length coded (see above). Thread-safe.
std::string encodePngRunLength(const cv::Mat& image);

}  // namespace followsim
