# The world map: OctoMap for static obstacles, FCL for collision and clearance.
auvnav_component(NAME maps PUBLIC_DEPS auvnav_sim auvnav_dep::octomap fcl)
