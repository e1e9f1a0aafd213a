#pragma once
/// Share links: a scene document and the planner settings in a URL fragment,
/// `<base>#scene=<base64url(raw DEFLATE("dualarm-link/1\n" settings "\n" scene))>`; the format
/// is docs/link-format.md. web/link.js implements the same codec in JavaScript, and the encoder is
/// one deterministic compressor, so the two give the same link byte for byte.
///
/// The decoder needs zlib's inflate and is compiled only where DUALARM_LINK_DECODER is defined
/// (the CMake option of that name, on in native builds); the wasm build has no zlib and only
/// encodes (the page inflates with the browser's DecompressionStream).
///
/// Every error is an InputError with one issue whose path is "link":
/// "link: the payload is not raw DEFLATE data".

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dualarm {

// Limits, the same in web/link.js.
inline constexpr std::size_t kMaxLinkPayloadChars = 65536;  // base64url characters
inline constexpr std::size_t kMaxLinkTextBytes = 1048576;   // 1 MiB, the inflated text
inline constexpr std::size_t kMaxLinkSettingsBytes = 4096;  // the settings line
inline constexpr std::string_view kLinkHeader = "dualarm-link/1";
inline constexpr std::string_view kLinkFragment = "#scene=";

/// What a link carries: the scene document and the settings (options JSON), each exactly as
/// encoded.
struct LinkTexts {
  std::string scene_text;
  std::string settings_text;
};

/// `base + "#scene=" + payload`. Throws InputError when the base holds a '#', the settings hold a
/// line break or are longer than kMaxLinkSettingsBytes, the text is not UTF-8 or longer than
/// kMaxLinkTextBytes, or the payload would be longer than kMaxLinkPayloadChars (a decoder would
/// refuse such a link).
std::string encode_link(std::string_view scene_text, std::string_view settings_text,
                        std::string_view base);

#if DUALARM_LINK_DECODER
/// The texts of a link (a whole URL, or only its fragment "#scene=..."). Accepts any raw DEFLATE
/// stream, refuses one that inflates past kMaxLinkTextBytes without inflating further. Throws
/// InputError naming what is wrong; the texts are not validated here (the scene and options
/// readers do that).
LinkTexts decode_link(std::string_view link);
#endif

// The pieces, for tests.

/// One LZ77 token of the encoder: a literal byte (length 0) or a match of `length` bytes
/// `distance` back.
struct LzToken {
  std::uint16_t length = 0;    // 0 for a literal, else 3 to 258
  std::uint16_t distance = 0;  // 1 to 32768 for a match
  std::uint8_t literal = 0;
};

/// The encoder's greedy LZ77 parse of `bytes` (hash chains, 32768-byte window, at most 64
/// candidates, longest match, ties to the nearest; docs/link-format.md).
std::vector<LzToken> lz77_tokens(std::string_view bytes);

/// Raw DEFLATE of `bytes`: one block with the fixed Huffman codes of the tokens above.
std::string deflate_fixed(std::string_view bytes);

/// RFC 4648 section 5 without padding.
std::string base64url_encode(std::string_view bytes);

/// The bytes of an unpadded base64url text. Throws InputError "link: the payload is not base64url
/// (...)" naming the first bad character (1-based, counted in characters).
std::string base64url_decode(std::string_view text);

}  // namespace dualarm
