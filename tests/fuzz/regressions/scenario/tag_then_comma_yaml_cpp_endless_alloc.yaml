!,an
criaa.,/e.f}
