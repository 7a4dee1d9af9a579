# Mission files, scenario suites, the episode loop, metrics and results files.
auvnav_component(NAME missions PUBLIC_DEPS auvnav_controllers)
