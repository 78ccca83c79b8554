# server/analysis: targets are added as the module is built (see SPEC §7).
