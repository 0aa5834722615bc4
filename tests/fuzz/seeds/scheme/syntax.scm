'(a . b) `(1 ,x ,@y) #'s #` #, #;(skipped) #| block #| nested |# |# [x {y}]
#!fold-case ABC #!no-fold-case DEF
