// placeholder so the target has a source until spectra lands
namespace slosh::spectra { int component_version() { return 1; } }
