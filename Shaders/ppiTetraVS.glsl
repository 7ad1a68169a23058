//VTK::System::Dec
// One point per tetrahedron: the geometry shader does the work, keyed on
// gl_PrimitiveIDIn (the position in the back-to-front order).
void main()
{
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
