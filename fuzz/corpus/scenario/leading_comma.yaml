# a comment
, zero
