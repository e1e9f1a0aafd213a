// The api's share-link door: the codec of link.h with the api's names, so that the CLI and the
// wasm module call one place.

#include "dualarm/api.h"
#include "dualarm/link.h"

namespace dualarm::api {

std::string encode_link(std::string_view scene_text, std::string_view options_text,
                        std::string_view base) {
  return dualarm::encode_link(scene_text, options_text, base);
}

#if DUALARM_LINK_DECODER
LinkTexts decode_link(std::string_view link) {
  return dualarm::decode_link(link);
}
#endif

}  // namespace dualarm::api
