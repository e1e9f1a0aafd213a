// libFuzzer target of the share-link decoder: any input is decoded without crash, hang or leak and
// within the memory its limits allow (a decompression bomb is refused after kMaxLinkTextBytes),
// every refusal is one InputError at "link" with a valid UTF-8 message, and what a link carries is
// what the readers then see: the scene reader and the options reader take the texts without crash.
// The texts of a link that decodes are encoded again and decode back to the same texts.
//
// An input that holds "#scene=" is a link; any other input is taken as the raw DEFLATE data of a
// payload and wrapped as "#scene=" + base64url(input), so that mutations reach the inflater and the
// framing behind it rather than only the base64url alphabet.

#include "dualarm/api.h"
#include "dualarm/link.h"
#include "dualarm/scene_io.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

constexpr const char* kFuzzTarget = "link_decoder_fuzz";

#include "fuzz_support.h"

namespace {

// link.h: every error of the codec is one issue whose path is "link".
void require_link_error(const dualarm::InputError& error) {
  const std::vector<dualarm::InputIssue>& issues = error.issues();
  if (issues.size() != 1 || issues[0].path != "link")
    fail("a link was refused other than with one issue at 'link'", error.what());
  require_printable(issues);
}

dualarm::LinkTexts decode_or_fail(const std::string& link) {
  try {
    return dualarm::decode_link(link);
  } catch (const dualarm::InputError& error) {
    fail("a link encoded from decoded texts does not decode", error.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::string link =
      input.find(dualarm::kLinkFragment) != std::string_view::npos
          ? std::string(input)
          : std::string(dualarm::kLinkFragment) + dualarm::base64url_encode(input);
  dualarm::LinkTexts texts;
  try {
    texts = dualarm::decode_link(link);
  } catch (const dualarm::InputError& error) {
    require_link_error(error);
    return 0;
  }
  if (texts.settings_text.size() > dualarm::kMaxLinkSettingsBytes ||
      texts.settings_text.find('\n') != std::string::npos) {
    fail("a link decoded to settings the format does not allow", texts.settings_text);
  }
  if (texts.scene_text.size() + texts.settings_text.size() > dualarm::kMaxLinkTextBytes)
    fail("a link decoded to more text than kMaxLinkTextBytes", link);

  // the readers behind the decoder, as the CLI calls them
  const dualarm::SceneReadResult scene = dualarm::read_scene(texts.scene_text);
  require_printable(scene.errors);
  require_printable(scene.warnings);
  try {
    (void)dualarm::api::read_plan_options(texts.settings_text);
  } catch (const dualarm::InputError& error) {
    require_printable(error.issues());
  }

  // the same texts again: the encoder refuses only a payload past the limit (its fixed Huffman
  // codes can be longer than the input's)
  std::string again;
  try {
    again = dualarm::encode_link(texts.scene_text, texts.settings_text, "");
  } catch (const dualarm::InputError& error) {
    require_link_error(error);
    if (error.issues()[0].message.rfind("the payload is longer than", 0) != 0)
      fail("the encoder refused the texts of a decoded link", error.what());
    return 0;
  }
  const dualarm::LinkTexts back = decode_or_fail(again);
  if (back.scene_text != texts.scene_text || back.settings_text != texts.settings_text)
    fail("a link encoded from decoded texts decodes to other texts", again);
  return 0;
}
