what: 'an evolution parent of one part: nothing to exchange'
workflow:
  parent: shape
error: no part groups
