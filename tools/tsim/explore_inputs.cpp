#include "explore_inputs.hpp"

#include <fstream>
#include <iterator>
#include <string_view>

#include "tsim/explore/candidate_files.hpp"
#include "tsim/formats/config_files.hpp"
#include "tsim/formats/input_error.hpp"
#include "tsim/formats/json_reader.hpp"

namespace tsim::tools {

using namespace tsim::topologies;

nlohmann::json edited_document(const std::vector<std::string>& settings, const std::string& file) {
    nlohmann::json document = load_json_file(file);
    for (const auto& s : settings) {
        const auto eq = s.find('=');
        if (eq == std::string::npos) throw InputError("--set", s, "expected KEY=VALUE");
        apply_setting(document, std::string_view(s).substr(0, eq), std::string_view(s).substr(eq + 1));
    }
    return document;
}

std::string search_inputs(const nlohmann::json& document, const Experiment& e, const VariantSpec& v) {
    const auto text_of = [](const std::string& path) {
        if (const auto built_in = built_in_text(path)) return std::string(*built_in);
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    };
    std::string out = document.dump() + "\n" + platform_document(v.platform).dump() + "\n";
    for (const auto& [part, file] : e.hardware) out += part + " " + file.json.dump() + "\n";
    return out + text_of(e.robot_path) + "\n" + text_of(e.trajectory_path);
}

}  // namespace tsim::tools
