#include "shared_simulations.hpp"

#include <set>
#include <utility>

#include "tsim/formats/json_reader.hpp"

namespace tsim::tools {

using namespace tsim::topologies;

std::string simulation_key(const SweepRun& run, const Experiment& e) {
    nlohmann::json document = run.experiment;
    document.erase("dt_s");
    document.erase("trajectory");
    std::set<std::string> files{run.file, e.robot_path};
    for (const auto& v : e.variants) {
        files.insert(v.mapping.where.file);
        files.insert(v.platform.where.file);
        for (const auto& b : v.platform.boards) files.insert(b.board.where.file);
    }
    files.erase(e.trajectory_path);  // a trajectory's only role is the samples' values
    std::string key = std::string(to_string(run.feeding)) + "\n" + document.dump() + "\n";
    for (const auto& f : files) key += f + "\n" + load_json_file(f).dump() + "\n";
    for (const auto& [part, file] : e.hardware) key += part + " " + file.json.dump() + "\n";
    return key;
}

SharedSimulations::Result SharedSimulations::get(const std::string& key, const std::function<SimulatedRun()>& simulate) {
    std::promise<std::shared_ptr<const SimulatedRun>> promise;
    {
        std::unique_lock lock(mutex_);
        if (const auto it = kept_.find(key); it != kept_.end()) {
            const Kept kept = it->second;
            lock.unlock();
            return {kept.get(), false};
        }
        kept_.emplace(key, promise.get_future().share());
        order_.push_back(key);
        if (order_.size() > capacity_) {
            kept_.erase(order_.front());
            order_.pop_front();
        }
        ++simulations_;
    }
    try {
        auto made = std::make_shared<SimulatedRun>(simulate());
        auto kept = std::make_shared<SimulatedRun>(*made);
        for (auto& v : kept->variants) v.tau.clear();  // each run's own come from the dynamics library
        promise.set_value(std::move(kept));
        return {std::move(made), true};
    } catch (...) {
        promise.set_exception(std::current_exception());
        throw;
    }
}

std::size_t SharedSimulations::simulations() const {
    std::lock_guard lock(mutex_);
    return simulations_;
}

}  // namespace tsim::tools
