# Global planning with OMPL.
auvnav_component(NAME planners PUBLIC_DEPS auvnav_maps auvnav_dep::ompl)
