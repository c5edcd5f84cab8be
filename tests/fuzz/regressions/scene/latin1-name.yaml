name: café
constraints: []
