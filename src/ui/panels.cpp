#include "ui/panels.hpp"

#include <algorithm>
#include <cstdint>
#include <imgui.h>
#include <imgui_stdlib.h>  // InputText over std::string: paths of any length
#include <vector>

#include "engine/settings.hpp"

namespace analogies::ui {

namespace {

void plot(const char* label, const std::deque<float>& history, const char* overlay) {
    const std::vector<float> values(history.begin(), history.end());
    ImGui::PlotLines(label, values.empty() ? nullptr : values.data(), static_cast<int>(values.size()), 0, overlay, 0.0f,
                     FLT_MAX, ImVec2(0, 32));  // two of them and every line fit the panel
}

constexpr float kThumbWidth = 56.0f, kThumbHeight = 42.0f, kThumbPadding = 2.0f, kThumbSpacing = 4.0f;

// The centre of a thumbnail of `aspect` (width / height) that fills the gallery's 4:3 box.
void cropToBox(float aspect, ImVec2& uv0, ImVec2& uv1) {
    const float box = kThumbWidth / kThumbHeight;
    const float keep = aspect > box ? box / aspect : aspect / box;
    uv0 = aspect > box ? ImVec2((1 - keep) / 2, 0) : ImVec2(0, (1 - keep) / 2);
    uv1 = aspect > box ? ImVec2((1 + keep) / 2, 1) : ImVec2(1, (1 + keep) / 2);
}

// A thumbnail of the gallery or the keyframes, framed in orange where it is the one in use; true when clicked.
bool thumbnailButton(unsigned texture, float aspect, bool in_use) {
    ImVec2 uv0, uv1;
    cropToBox(aspect, uv0, uv1);
    ImGui::PushStyleColor(ImGuiCol_Button, in_use ? ImVec4(1.0f, 0.6f, 0.1f, 1.0f) : ImVec4(0, 0, 0, 0));
    const bool clicked =
        ImGui::ImageButton(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture)),
                           ImVec2(kThumbWidth, kThumbHeight), uv0, uv1, static_cast<int>(kThumbPadding));
    ImGui::PopStyleColor();
    return clicked;
}

std::string styleLine(int index, const StyleFolder& style) {
    const std::string& about = style.settings.description;
    return std::to_string(index + 1) + ": " + style.name + (about.empty() ? "" : " - " + about);
}

}  // namespace

void ShowStatsPanel(const UiState& state, const LiveStats& live, const FrameStats& frame, UiActions& actions) {
    ImGui::SetNextWindowPos(ImVec2(10, 500), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(420, 210), ImGuiCond_FirstUseEver);
    ImGui::Begin("Live figures");
    ImGui::Text("input %.1f fps   output %.1f fps   dropped %ld", live.input_fps, live.output_fps, live.dropped);
    ImGui::Text("working size %dx%d%s", live.working_size.width, live.working_size.height,
                live.working_size_adapts ? " (auto)" : "");
    ImGui::Text("latency capture->display %.0f ms (synthesis median %.0f, p95 %.0f)", state.display_latency_ms,
                live.latency_median_ms, live.latency_p95_ms);
    ImGui::Text("frame: motion %.1f ms, synthesis %.1f ms, total %.1f ms", frame.motion_ms, frame.synthesis_ms,
                frame.total_ms);
    ImGui::Text("modes: copy %.0f%%  shortcut %.0f%%  full %.0f%%", 100 * frame.modeShare(PixelMode::Copy),
                100 * frame.modeShare(PixelMode::Shortcut),
                100 * (frame.modeShare(PixelMode::Full) + frame.modeShare(PixelMode::FirstFrame)));
    ImGui::SameLine();  // a line more would not fit the panel
    if (live.cuts > 0)
        ImGui::Text("  cuts %ld, last at %ld", live.cuts, live.last_cut_frame);
    else
        ImGui::Text("  cuts 0");
    if (!live.virtual_camera_path.empty())
        ImGui::Text("virtual camera %s: %ld frames, %ld dropped", live.virtual_camera_path.c_str(),
                    live.virtual_camera_written, live.virtual_camera_dropped);
    plot("output fps", state.output_fps, nullptr);
    plot("latency ms", state.latency_ms, nullptr);
    if (live.source_ended) {
        ImGui::TextColored(ImVec4(1, 0.5f, 0.2f, 1), "the source has ended (camera gone or file over)");
        ImGui::SameLine();
        actions.reopen |= ImGui::Button("reopen");
    }
    if (!live.error.empty()) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "%s", live.error.c_str());
    ImGui::End();
}

namespace {

// The control of one setting of the table (a slider, a checkbox or a list); true where the user
// changed it, with the rules between settings kept.
bool SettingControl(const Setting& setting, TemporalParams& params) {
    std::string label(setting.key);
    std::replace(label.begin(), label.end(), '_', ' ');
    double value = setting.get(params);
    bool changed = false;
    if (setting.choices == std::vector<std::string_view>{"off", "on"}) {
        bool on = value != 0.0;
        changed = ImGui::Checkbox(label.c_str(), &on);
        value = on;
    } else if (!setting.choices.empty()) {
        std::string items;  // ImGui's list: each word ends in '\0'
        for (std::string_view word : setting.choices) items += std::string(word) + '\0';
        int index = static_cast<int>(value);
        changed = ImGui::Combo(label.c_str(), &index, items.c_str());
        value = index;
    } else if (setting.step > 0) {  // the slider steps over the values; it shows the value itself
        int index = static_cast<int>((value - setting.min) / setting.step);
        const int last = static_cast<int>((setting.control_max - setting.min) / setting.step);
        changed = ImGui::SliderInt(label.c_str(), &index, 0, last, setting.format(value).c_str());
        value = setting.min + index * setting.step;
    } else {
        float number = static_cast<float>(value);
        changed = ImGui::SliderFloat(label.c_str(), &number, static_cast<float>(setting.min),
                                     static_cast<float>(setting.control_max), "%.2f");
        value = number;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", setting.helpText().c_str());
    if (!changed) return false;
    setting.set(params, value);
    keepRules(params, setting.key);
    return true;
}

}  // namespace

void ShowControlsPanel(UiState& state, const LiveStats& live, UiActions& actions) {
    ImGui::SetNextWindowPos(ImVec2(440, 500), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(520, 256), ImGuiCond_FirstUseEver);
    ImGui::Begin("Method");
    ImGui::TextDisabled("live from the next frame:");
    for (const Setting& setting : settingsTable())
        if (setting.control_max > 0 && setting.effect == SettingEffect::NextFrame)
            actions.params_changed |= SettingControl(setting, state.params);
    ImGui::TextDisabled("start a new shot:");
    for (const Setting& setting : settingsTable())
        if (setting.control_max > 0 && setting.effect != SettingEffect::NextFrame)
            actions.params_changed |= SettingControl(setting, state.params);
    const char* sizes[] = {"160x120", "320x240", "640x480"};
    actions.size_changed |= ImGui::Combo("working size", &state.size_index, sizes, kWorkingSizeCount);
    actions.reset |= ImGui::Button("reset temporal state");
    ImGui::SameLine();
    actions.toggle_pause |= ImGui::Button(live.paused ? "resume" : "pause");
    ImGui::SameLine();
    actions.step |= ImGui::Button("step");
    ImGui::SameLine();
    actions.screenshot |= ImGui::Button("screenshot");
    ImGui::InputText("A", &state.a_path);
    ImGui::InputText("A'", &state.a_prime_path);
    actions.load_style |= ImGui::Button("load style");
    ImGui::SameLine();
    actions.use_frame_as_a |= ImGui::Button("use current frame as A");
    ImGui::InputText("record to", &state.record_path);
    actions.toggle_record |= ImGui::Button(live.recording ? "stop recording" : "record");
    if (live.recording) {
        ImGui::SameLine();
        ImGui::Text("%s: %d frames, queue %d, synthesis waited %.0f ms", live.record_path.c_str(), live.record_written,
                    live.record_queued, live.record_blocked_ms);
    }
    ImGui::SliderFloat("mode overlay", &state.overlay, 0.0f, 1.0f, "%.2f");
    ImGui::Checkbox("input beside output", &state.side_by_side);
    if (!state.message.empty()) ImGui::TextWrapped("%s", state.message.c_str());
    ImGui::End();
}

void ShowStylesPanel(UiState& state, UiActions& actions) {
    ImGui::SetNextWindowPos(ImVec2(968, 500), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(302, 210), ImGuiCond_FirstUseEver);
    ImGui::Begin("Styles");
    const bool from_folder = state.style_index >= 0 && state.keyframe_in_use < 0;
    if (from_folder) {
        const StyleCard& current = state.styles[state.style_index];
        ImGui::Text("%d: %s", state.style_index + 1, current.folder.name.c_str());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", styleLine(state.style_index, current.folder).c_str());
    } else {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped(state.keyframe_in_use >= 0
                               ? "a keyframe is in use: no style folder to save to"
                               : "this pair (--a/--ap, or dropped) is no style folder: nothing to save to");
        ImGui::PopStyleColor();
    }
    ImGui::BeginDisabled(!from_folder);
    actions.save_style_settings |= ImGui::Button("save these settings to the style");
    const ImVec2 button_min = ImGui::GetItemRectMin(), button_size = ImGui::GetItemRectSize();
    state.save_settings_button = {static_cast<int>(button_min.x), static_cast<int>(button_min.y),
                                  static_cast<int>(button_size.x), static_cast<int>(button_size.y)};
    ImGui::EndDisabled();
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(kThumbSpacing, kThumbSpacing));
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    const int count = static_cast<int>(state.styles.size());
    for (int i = 0; i < count; ++i) {
        const StyleCard& card = state.styles[i];
        ImGui::PushID(i);
        if (thumbnailButton(card.texture, card.aspect, i == state.style_index && state.keyframe_in_use < 0))
            actions.choose_style = i;
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s\n%s", styleLine(i, card.folder).c_str(), card.folder.dir.c_str());
        ImGui::PopID();
        const float next_right = ImGui::GetItemRectMax().x + kThumbSpacing + kThumbWidth + 2 * kThumbPadding;
        if (i + 1 < count && next_right <= right) ImGui::SameLine();
    }
    ImGui::PopStyleVar();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("keys 1-9 pick; drop a painting: a new style, A and A' at once: a pair");
    ImGui::PopStyleColor();
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.3f, 0.3f, 1));
    for (const std::string& problem : state.style_problems) ImGui::TextWrapped("%s", problem.c_str());
    ImGui::PopStyleColor();
    ImGui::End();
}

void ShowKeyframesPanel(const UiState& state, UiActions& actions) {
    // As tall as what it holds, its foot kept on the figures' head: over as little of the input as it
    // can (an auto-sized window is placed by its size, known from its second frame on).
    ImGui::SetNextWindowPos(ImVec2(10, 490), ImGuiCond_Always, ImVec2(0, 1));
    ImGui::Begin("Keyframes", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    actions.add_keyframe |= ImGui::Button("keyframe (K)");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "writes this input frame as NNNNN.png and a copy to paint, NNNNN-paint.png: save the\n"
            "painted copy from any paint program and the output takes it up");
    ImGui::SameLine();
    ImGui::BeginDisabled(state.keyframe_in_use < 0);
    actions.back_to_style |= ImGui::Button("back to the style");
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("copy path")) ImGui::SetClipboardText(state.keyframes_folder.c_str());
    ImGui::TextWrapped("%s", state.keyframes_folder.c_str());
    for (size_t i = 0; i < state.keyframes.size(); ++i) {
        const KeyframeCard& card = state.keyframes[i];
        const int index = static_cast<int>(i);
        ImGui::PushID(index);
        ImGui::BeginDisabled(!card.painted);
        if (thumbnailButton(card.texture, card.aspect, index == state.keyframe_in_use)) actions.choose_keyframe = index;
        ImGui::EndDisabled();
        ImGui::PopID();
        ImGui::SameLine();
        if (index == state.keyframe_preparing)
            ImGui::Text("%05d: building its style... %.1f s", card.number, state.preparing_s);
        else if (index == state.keyframe_in_use)
            ImGui::Text("%05d: in use", card.number);
        else
            ImGui::Text("%05d: %s", card.number, card.painted ? "painted: click to use" : "waiting for paint");
    }
    if (!state.keyframe_note.empty()) ImGui::TextWrapped("%s", state.keyframe_note.c_str());
    ImGui::End();
}

}  // namespace analogies::ui
