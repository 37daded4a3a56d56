#include "replay/replay_page.hpp"

#include <stdexcept>

#include "replay/replay_page_template.hpp"

namespace gremlins::replay {

std::string replay_html(std::string_view packed) {
  const std::string_view page(detail::replay_page_template);
  const std::string_view mark = "/*GREMLINS_DATA*/";
  const auto at = page.find(mark);
  if (at == std::string_view::npos) throw std::logic_error("replay page template has no data mark");
  std::string out;
  out.reserve(page.size() + packed.size() + packed.size() / 64);
  out.append(page.substr(0, at));
  for (std::size_t i = 0; i < packed.size(); ++i) {
    if (packed[i] == '<' && i + 1 < packed.size() && packed[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += packed[i];
    }
  }
  out.append(page.substr(at + mark.size()));
  return out;
}

}  // namespace gremlins::replay
