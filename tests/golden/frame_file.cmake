# frame_file(N VAR): VAR = the name D3D9EMU_CAPTURE gives frame N, frame_NNNNN.png.
function(frame_file n var)
  string(LENGTH "${n}" digits)
  math(EXPR zeros "5 - ${digits}")
  string(REPEAT "0" ${zeros} pad)
  set(${var} frame_${pad}${n}.png PARENT_SCOPE)
endfunction()
