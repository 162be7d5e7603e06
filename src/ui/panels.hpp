// The ImGui panels of the live window: one free function per panel over a plain state struct,
// called from the main thread only (Dear ImGui's immediate-mode style).
#pragma once
#include "ui/ui_state.hpp"
#include "video/live_pipeline.hpp"

namespace analogies::ui {

void ShowStatsPanel(const UiState& state, const LiveStats& live, const FrameStats& frame, UiActions& actions);
void ShowControlsPanel(UiState& state, const LiveStats& live, UiActions& actions);
void ShowStylesPanel(UiState& state, UiActions& actions);
void ShowKeyframesPanel(const UiState& state, UiActions& actions);

}  // namespace analogies::ui
