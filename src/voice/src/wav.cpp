// RIFF/WAVE reading and writing. errand reads WAV itself rather than through libsox so that every
// chunk size is checked against the bytes actually there and every problem becomes a LoadError
// with the byte offset, instead of a message on stderr and a null pointer.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>

#include "errand/common/atomic_file.hpp"
#include "errand/common/error.hpp"
#include "errand/voice/audio.hpp"

namespace errand::voice {
namespace {

constexpr std::uint16_t format_pcm = 1;
constexpr std::uint16_t format_float = 3;
constexpr std::uint16_t format_extensible = 0xFFFE;
constexpr std::uint32_t size_to_end_of_file = 0xFFFFFFFFu;  // what streaming writers put in data
constexpr int min_rate = 1000;
constexpr int max_rate = 768000;
constexpr std::uint16_t max_channels = 64;

struct WavFormat {
  std::uint16_t tag = 0;
  std::uint16_t channels = 0;
  std::uint32_t sample_rate = 0;
  std::uint16_t block_align = 0;
  std::uint16_t bits = 0;
};

// Reads little-endian fields at checked offsets; every failure names the source and offset.
class ByteReader {
 public:
  ByteReader(std::span<const std::uint8_t> bytes, const std::string& source)
      : bytes_(bytes), source_(source) {}

  [[noreturn]] void fail(std::size_t offset, const std::string& what) const {
    throw LoadError({source_, 0, 0}, "WAV: " + what + " (at byte offset " + std::to_string(offset) + ")");
  }

  [[nodiscard]] std::size_t size() const { return bytes_.size(); }

  void require(std::size_t offset, std::size_t count, const std::string& what) const {
    if (offset > bytes_.size() || count > bytes_.size() - offset) {
      fail(offset, "file ends inside the " + what + " (needs " + std::to_string(count) +
                       " bytes, " + std::to_string(offset > bytes_.size() ? 0 : bytes_.size() - offset) +
                       " left; truncated file?)");
    }
  }

  [[nodiscard]] std::uint16_t u16(std::size_t offset) const {
    return static_cast<std::uint16_t>(bytes_[offset] | (bytes_[offset + 1] << 8));
  }
  [[nodiscard]] std::uint32_t u32(std::size_t offset) const {
    return static_cast<std::uint32_t>(bytes_[offset]) | (static_cast<std::uint32_t>(bytes_[offset + 1]) << 8) |
           (static_cast<std::uint32_t>(bytes_[offset + 2]) << 16) |
           (static_cast<std::uint32_t>(bytes_[offset + 3]) << 24);
  }
  [[nodiscard]] std::string tag(std::size_t offset) const {
    std::string text;
    for (std::size_t i = 0; i < 4; ++i) {
      const auto c = static_cast<char>(bytes_[offset + i]);
      text += (c >= 32 && c < 127) ? c : '?';
    }
    return text;
  }
  [[nodiscard]] bool tag_is(std::size_t offset, const char* four) const {
    return std::memcmp(bytes_.data() + offset, four, 4) == 0;
  }
  [[nodiscard]] const std::uint8_t* at(std::size_t offset) const { return bytes_.data() + offset; }

 private:
  std::span<const std::uint8_t> bytes_;
  const std::string& source_;
};

WavFormat parse_format(const ByteReader& in, std::size_t offset, std::uint32_t size) {
  if (size < 16) in.fail(offset, "fmt chunk is " + std::to_string(size) + " bytes, at least 16 are needed");
  WavFormat format;
  format.tag = in.u16(offset);
  format.channels = in.u16(offset + 2);
  format.sample_rate = in.u32(offset + 4);
  format.block_align = in.u16(offset + 12);
  format.bits = in.u16(offset + 14);
  if (format.tag == format_extensible) {
    if (size < 40) in.fail(offset, "WAVE_FORMAT_EXTENSIBLE fmt chunk is " + std::to_string(size) + " bytes, 40 are needed");
    const std::uint16_t extension_size = in.u16(offset + 16);
    if (extension_size < 22) in.fail(offset + 16, "WAVE_FORMAT_EXTENSIBLE extension is " + std::to_string(extension_size) + " bytes, 22 are needed");
    const std::uint16_t valid_bits = in.u16(offset + 18);
    if (valid_bits > format.bits) {
      in.fail(offset + 18, std::to_string(valid_bits) + " valid bits in a " + std::to_string(format.bits) + "-bit container");
    }
    // The sub-format GUID is {tag}-0000-0010-8000-00aa00389b71; its first two bytes are the tag.
    static constexpr std::array<std::uint8_t, 14> guid_tail = {0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x80,
                                                               0x00, 0x00, 0xAA, 0x00, 0x38, 0x9B, 0x71};
    if (std::memcmp(in.at(offset + 26), guid_tail.data(), guid_tail.size()) != 0) {
      in.fail(offset + 24, "WAVE_FORMAT_EXTENSIBLE sub-format is not a standard PCM or float GUID");
    }
    format.tag = in.u16(offset + 24);
  }
  const std::size_t format_offset = offset;
  if (format.tag != format_pcm && format.tag != format_float) {
    in.fail(format_offset, "sample format " + std::to_string(format.tag) +
                               " is not supported (errand reads PCM, format 1, and IEEE float, format 3)");
  }
  if (format.channels == 0 || format.channels > max_channels) {
    in.fail(format_offset + 2, std::to_string(format.channels) + " channels (1 to " + std::to_string(max_channels) + " are read)");
  }
  if (format.sample_rate < static_cast<std::uint32_t>(min_rate) || format.sample_rate > static_cast<std::uint32_t>(max_rate)) {
    in.fail(format_offset + 4, "sample rate " + std::to_string(format.sample_rate) + " Hz is outside " +
                                   std::to_string(min_rate) + " to " + std::to_string(max_rate) + " Hz");
  }
  const bool bits_ok = format.tag == format_pcm
                           ? (format.bits == 8 || format.bits == 16 || format.bits == 24 || format.bits == 32)
                           : (format.bits == 32 || format.bits == 64);
  if (!bits_ok) {
    in.fail(format_offset + 14, std::to_string(format.bits) + "-bit " + (format.tag == format_pcm ? "PCM" : "float") +
                                    " samples are not supported (PCM 8/16/24/32, float 32/64)");
  }
  const auto expected_align = static_cast<std::uint32_t>(format.channels) * (format.bits / 8u);
  if (format.block_align != expected_align) {
    in.fail(format_offset + 12, "block align " + std::to_string(format.block_align) + " does not match " +
                                    std::to_string(format.channels) + " channels of " + std::to_string(format.bits) +
                                    " bits (" + std::to_string(expected_align) + ")");
  }
  return format;
}

// One sample as a value in [-1, 1].
double decode_sample(const std::uint8_t* p, const WavFormat& format) {
  if (format.tag == format_float) {
    double value = 0;
    if (format.bits == 32) {
      std::uint32_t bits = static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
                           (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
      float f = 0;
      std::memcpy(&f, &bits, sizeof f);
      value = f;
    } else {
      std::uint64_t bits = 0;
      for (int i = 7; i >= 0; --i) bits = (bits << 8) | p[i];
      std::memcpy(&value, &bits, sizeof value);
    }
    if (!std::isfinite(value)) return 0.0;  // a NaN or infinity in a file is noise, not a crash
    return std::clamp(value, -1.0, 1.0);
  }
  switch (format.bits) {
    case 8: return (static_cast<int>(p[0]) - 128) / 128.0;
    case 16: return static_cast<std::int16_t>(p[0] | (p[1] << 8)) / 32768.0;
    case 24: {
      std::int32_t v = p[0] | (p[1] << 8) | (p[2] << 16);
      if (v & 0x800000) v -= 0x1000000;
      return v / 8388608.0;
    }
    default: {
      const std::uint32_t u = static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
                              (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
      return static_cast<std::int32_t>(u) / 2147483648.0;
    }
  }
}

std::int16_t to_int16(double value) {
  const double scaled = std::round(value * 32768.0);
  return static_cast<std::int16_t>(std::clamp(scaled, -32768.0, 32767.0));
}

Audio decode_frames(const ByteReader& in, std::size_t offset, std::size_t size, const WavFormat& format) {
  Audio audio;
  audio.sample_rate = static_cast<int>(format.sample_rate);
  const std::size_t frames = size / format.block_align;
  audio.samples.reserve(frames);
  const std::size_t sample_bytes = format.bits / 8u;
  for (std::size_t frame = 0; frame < frames; ++frame) {
    const std::uint8_t* p = in.at(offset + frame * format.block_align);
    double sum = 0;
    for (std::size_t channel = 0; channel < format.channels; ++channel) sum += decode_sample(p + channel * sample_bytes, format);
    audio.samples.push_back(to_int16(sum / format.channels));
  }
  return audio;
}

struct ParsedWav {
  WavFormat format;
  Audio audio;  // mono at the file's rate
};

ParsedWav parse(std::span<const std::uint8_t> bytes, const std::string& source) {
  const ByteReader in(bytes, source);
  in.require(0, 12, "RIFF header");
  if (in.tag_is(0, "RIFX")) in.fail(0, "big-endian RIFX files are not supported");
  if (in.tag_is(0, "RF64")) in.fail(0, "RF64 files are not supported");
  if (!in.tag_is(0, "RIFF")) in.fail(0, "not a WAV file: starts with '" + in.tag(0) + "', not 'RIFF'");
  if (!in.tag_is(8, "WAVE")) in.fail(8, "RIFF form is '" + in.tag(8) + "', not 'WAVE'");
  const std::uint32_t riff_size = in.u32(4);
  if (riff_size < 4) in.fail(4, "RIFF size " + std::to_string(riff_size) + " is too small to hold 'WAVE'");
  // Chunks are read up to the end the RIFF header declares; a declared end beyond the file means
  // the file was cut short, which is reported where a chunk runs past the end.
  const std::size_t riff_end = std::min<std::size_t>(bytes.size(), 8 + static_cast<std::size_t>(riff_size));

  std::optional<WavFormat> format;
  std::size_t offset = 12;
  while (offset + 8 <= riff_end) {
    const std::string id = in.tag(offset);
    const std::uint32_t declared = in.u32(offset + 4);
    const std::size_t body = offset + 8;
    if (in.tag_is(offset, "data")) {
      if (!format) in.fail(offset, "data chunk comes before the fmt chunk");
      std::size_t size = declared;
      if (declared == size_to_end_of_file) size = bytes.size() - body;
      in.require(body, size, "data chunk");
      if (size % format->block_align != 0) {
        in.fail(offset + 4, "data chunk of " + std::to_string(size) + " bytes is not a whole number of " +
                                std::to_string(format->block_align) + "-byte frames");
      }
      return {*format, decode_frames(in, body, size, *format)};
    }
    in.require(body, declared, "'" + id + "' chunk");
    if (in.tag_is(offset, "fmt ")) {
      if (format) in.fail(offset, "second fmt chunk");
      format = parse_format(in, body, declared);
    }
    // RIFF chunks are padded to an even size.
    offset = body + declared + (declared % 2);
  }
  if (!format) in.fail(offset, "no fmt chunk before the end of the file");
  in.fail(offset, "no data chunk before the end of the file");
}

}  // namespace

Audio parse_wav_native_rate(std::span<const std::uint8_t> bytes, const std::string& source_name) {
  return parse(bytes, source_name).audio;
}

Audio parse_wav(std::span<const std::uint8_t> bytes, const std::string& source_name) {
  Audio audio = parse_wav_native_rate(bytes, source_name);
  if (audio.sample_rate == recognition_sample_rate) return audio;
  return resample(audio, recognition_sample_rate);
}

namespace {
std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path) {
  const std::string content = read_file(path);
  return {content.begin(), content.end()};
}
}  // namespace

Audio read_wav(const std::filesystem::path& path) {
  const auto bytes = read_bytes(path);
  return parse_wav(bytes, path.string());
}

std::string encode_wav(const Audio& audio) {
  if (audio.sample_rate <= 0) throw std::invalid_argument("WAV: sample rate " + std::to_string(audio.sample_rate) + " is not positive");
  const std::uint64_t data_bytes = audio.samples.size() * 2ull;
  if (data_bytes > 0xFFFFFFFFull - 36) throw std::invalid_argument("WAV: audio too long for a RIFF file (4 GiB)");
  std::string out;
  out.reserve(44 + data_bytes);
  const auto put16 = [&out](std::uint32_t v) {
    out += static_cast<char>(v & 0xFF);
    out += static_cast<char>((v >> 8) & 0xFF);
  };
  const auto put32 = [&](std::uint32_t v) {
    put16(v & 0xFFFF);
    put16(v >> 16);
  };
  const auto rate = static_cast<std::uint32_t>(audio.sample_rate);
  out += "RIFF";
  put32(static_cast<std::uint32_t>(36 + data_bytes));
  out += "WAVEfmt ";
  put32(16);
  put16(format_pcm);
  put16(1);
  put32(rate);
  put32(rate * 2);
  put16(2);
  put16(16);
  out += "data";
  put32(static_cast<std::uint32_t>(data_bytes));
  for (const std::int16_t sample : audio.samples) put16(static_cast<std::uint16_t>(sample));
  return out;
}

void write_wav(const std::filesystem::path& path, const Audio& audio) {
  write_file_atomically(path, encode_wav(audio));
}

void append_wav(const std::filesystem::path& path, const Audio& audio) {
  std::error_code ignored;
  if (!std::filesystem::exists(path, ignored) || std::filesystem::file_size(path, ignored) == 0) {
    write_wav(path, audio);
    return;
  }
  const auto bytes = read_bytes(path);
  ParsedWav existing = parse(bytes, path.string());
  if (existing.format.tag != format_pcm || existing.format.bits != 16 || existing.format.channels != 1) {
    throw LoadError({path.string(), 0, 0},
                    "WAV: errand appends only to 16-bit mono PCM files; this one has " +
                        std::to_string(existing.format.channels) + " channel(s) of " +
                        std::to_string(existing.format.bits) + "-bit " +
                        (existing.format.tag == format_pcm ? "PCM" : "float") + " samples");
  }
  append_audio(existing.audio, audio);
  write_wav(path, existing.audio);
}

}  // namespace errand::voice
