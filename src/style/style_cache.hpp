// Prepared style models on disk: the StyleModelStore the commands and the live app use, so that a
// style prepared once (for one working size and settings) starts in milliseconds afterwards.
//
// One file per StyleModelKey in a cache folder. A file is written under a partial name and
// renamed when whole, so a reader only ever opens whole files, and two runs keeping one model
// both succeed. Each file holds its format, its key and a checksum of its bytes: one that is of
// another format, holds another key or fails its checksum or its checks is built again and
// replaced, never trusted. Files not used for longest are removed beyond a budget.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "engine/style_model_store.hpp"

namespace analogies {

class StyleCache final : public StyleModelStore {
public:
    using Note = std::function<void(const std::string&)>;  // one line for the user (thread-safe)
    static constexpr uint64_t kDefaultBudgetBytes = uint64_t{1} << 30;

    // folder: created (mode 0700) when the first model is kept.
    StyleCache(std::string folder, Note note, uint64_t budget_bytes = kDefaultBudgetBytes);

    // $ANALOGIES_CACHE, else $XDG_CACHE_HOME/analogies where that is an absolute path, else
    // $HOME/.cache/analogies; empty where none of them is set.
    static std::string defaultFolder();

    std::unique_ptr<StyleModel> find(const StyleModelKey& key) override;
    void keep(const StyleModelKey& key, const StyleModel& model) override;

    const std::string& folder() const { return folder_; }
    std::string pathFor(const StyleModelKey& key) const;

private:
    void removeOverBudget(const std::string& kept);

    std::string folder_;
    Note note_;
    uint64_t budget_bytes_;
    bool cannot_write_ = false;  // said once; models are then built each run
};

}  // namespace analogies
