#include "json_path_parser.hpp"

#include <stdexcept>

#include "scenario_json.hpp"

namespace coop::tools {
namespace {

using json = nlohmann::json;

// Forwards every event to nlohmann's DOM builder and keeps the current path.
class PathSax {
 public:
  explicit PathSax(json& out) : dom_(out, true) {}

  bool null() { return value(dom_.null()); }
  bool boolean(bool v) { return value(dom_.boolean(v)); }
  bool number_integer(json::number_integer_t v) { return value(dom_.number_integer(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return value(dom_.number_unsigned(v)); }
  bool number_float(json::number_float_t v, const std::string& s) {
    return value(dom_.number_float(v, s));
  }
  bool string(std::string& v) { return value(dom_.string(v)); }
  bool binary(json::binary_t& v) { return value(dom_.binary(v)); }
  bool start_object(std::size_t n) {
    frames_.push_back({false, 0, ""});
    return dom_.start_object(n);
  }
  bool key(std::string& k) {
    frames_.back().key = k;
    return dom_.key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return value(dom_.end_object());
  }
  bool start_array(std::size_t n) {
    frames_.push_back({true, 0, ""});
    return dom_.start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return value(dom_.end_array());
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    std::string where = path();
    throw ScenarioError(std::string("malformed JSON") + (where.empty() ? "" : " at " + where) +
                        ": " + e.what());
  }

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::string key;
  };

  // A completed value advances the index of the enclosing array.
  bool value(bool ok) {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return ok;
  }

  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array) {
        p += "[" + std::to_string(f.index) + "]";
      } else if (!f.key.empty()) {
        p += (p.empty() ? "" : ".") + f.key;
      }
    }
    return p;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Frame> frames_;
};

}  // namespace

json parseJsonWithPaths(std::istream& in) {
  json out;
  PathSax sax(out);
  json::sax_parse(in, &sax);
  return out;
}

}  // namespace coop::tools
