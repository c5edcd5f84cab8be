? {k: v}
: 1
name: x
