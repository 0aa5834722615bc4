#0=(a b . #0#)
#(1 2.5 "s\x41;" #\space #\x3bb) #u8(0 255)
#hash((a . 1) (b . 2)) #&box #:kw |a b| 1/3 -0.0 +inf.0 +nan.0 1e300 #e1.5 #x-ff #b101 3+4i
