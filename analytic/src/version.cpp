// placeholder so the target has a source until analytic lands
namespace slosh::analytic { int component_version() { return 1; } }
