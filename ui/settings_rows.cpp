#include "settings_rows.h"

namespace quartet::ui {

std::span<const SettingsHeader> settingsHeaders() {
  static constexpr SettingsHeader kHeaders[] = {
      {EditTier::Proposal, "Proposal (Metropolis chains)"},
      {EditTier::Estimator, "Estimator"},
      {EditTier::Scene, "Scene"},
  };
  return kHeaders;
}

std::vector<SettingRow> settingRows(const SessionSettings& s, EditTier tier) {
  std::vector<SettingRow> rows;
  for (const SettingSpec& spec : settingTable()) {
    if (!spec.settingsRow || spec.tier != tier) continue;
    SettingRow row{&spec, std::string(spec.label), spec.tier, settingText(spec, s), {}};
    const nlohmann::json v = settingValue(spec, s);
    if (!spec.zeroMeans.empty() && v.is_number() && v.get<double>() == 0.0) {
      row.zeroText = std::string(spec.zeroMeans);
      row.value = row.zeroText;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace quartet::ui
