// placeholder so the target has a source until pipeline lands
namespace slosh::pipeline { int component_version() { return 1; } }
