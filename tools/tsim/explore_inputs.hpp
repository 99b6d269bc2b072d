#pragma once
// What `tsim explore` reads: the experiment edited by --set, and the text its records'
// fingerprint covers.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tsim/formats/experiment.hpp"

namespace tsim::tools {

// The experiment file's JSON with each --set KEY=VALUE applied, as tsim run's.
nlohmann::json edited_document(const std::vector<std::string>& settings, const std::string& file);

// What the search's results depend on, as text for the records' fingerprint: the experiment
// document after --set, and what the files it names hold (the platform with its boards inlined,
// every hardware file with its overrides, the robot and the trajectory), so that records made
// before one of them was edited are refused rather than resumed.
std::string search_inputs(const nlohmann::json& document, const topologies::Experiment& e, const topologies::VariantSpec& v);

}  // namespace tsim::tools
