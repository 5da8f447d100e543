// placeholder so the target has a source until solver lands
namespace slosh::solver { int component_version() { return 1; } }
