// The resource library needs one object of its own; the forms come in through qt_add_resources.
namespace acrl {
int resourcesLinked() { return 1; }
}  // namespace acrl
